"""The README's synthesis picture: one word's curves, the VTU method against the baselines.

    .venv/bin/python docs/synth_figure.py [--bank results/bank/merged.xml] [--word wash]

Writes docs/synth_wash.png (or docs/synth_<word>.png).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from vtukit.core.config import PROJECT_DIR  # noqa: E402
from vtukit.synth.baselines import METHODS  # noqa: E402
from vtukit.synth.frontend import from_text, map_for_bank  # noqa: E402
from vtukit.synth.synthesize import load_chain, synthesize  # noqa: E402

CURVES = [
    (8, 1, "upper lip centre, y"),
    (9, 1, "lower lip centre, y"),
    (8, 2, "upper lip centre, z"),
    (1, 0, "left commissure, x"),
]
STYLES = {"vtu": ("black", "-", 2.0), "linear": ("tab:blue", ":", 1.2),
          "cosine": ("tab:green", "--", 1.2), "cohen-massaro": ("tab:red", "-.", 1.2)}  # fmt: skip


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bank", type=Path, default=PROJECT_DIR / "results/bank/merged.xml")
    parser.add_argument("--word", default="wash")
    args = parser.parse_args()
    chain = load_chain([args.bank], ["merged"])
    vmap = map_for_bank(chain.primary.map_name, None, str(args.bank))
    utterance = from_text(args.word, vmap)
    tracks = {m: synthesize(utterance, chain, m) for m in METHODS}
    fps = float(tracks["vtu"].motion.attrs["fps"])
    centres = [int(c) for c in tracks["vtu"].provenance["attrs"]["centres"].split()]
    fig, axes = plt.subplots(len(CURVES), 1, figsize=(7, 6.4), sharex=True)
    for ax, (marker, axis, label) in zip(axes, CURVES, strict=True):
        column = tracks["vtu"].motion.ids.index(marker)
        for method, synth in tracks.items():
            colour, style, width = STYLES[method]
            times = [f / fps for f in range(len(synth.motion.frames))]
            ax.plot(times, synth.motion.frames[:, column, axis], style, color=colour, lw=width,
                    label=method)  # fmt: skip
        for centre, viseme in zip(centres, utterance.visemes, strict=True):
            ax.axvline(centre / fps, color="0.8", lw=0.8, zorder=0)
            if ax is axes[0]:
                label_x = ax.get_xaxis_transform()
                name = vmap.visemes[viseme].label
                ax.text(centre / fps, 1.02, name, transform=label_x, ha="center", fontsize=8)
        ax.set_ylabel(label, fontsize=8)
        ax.tick_params(labelsize=8)
    axes[-1].set_xlabel("s", fontsize=8)
    axes[0].legend(fontsize=7, ncol=4, loc="lower left", bbox_to_anchor=(0, 1.12), frameon=False)
    fig.suptitle(f'"{args.word}" from the demo\'s merged bank (lip-relative units)', fontsize=9)
    fig.tight_layout()
    out = PROJECT_DIR / "docs" / f"synth_{args.word}.png"
    fig.savefig(out, dpi=90)
    print(out)


if __name__ == "__main__":
    main()
