"""The run summary `make demo` ends with: products counted, stage times from benchmark files."""

from __future__ import annotations

from vtukit.cli import main
from vtukit.core.run_summary import stage_times, summary

HEADER = "s\th:m:s\tmax_rss\tmax_vms\tmax_uss\tmax_pss\tio_in\tio_out\tmean_load\tcpu_time\n"


def bench(path, seconds: float, cpu: float) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(HEADER + f"{seconds}\t0:00:01\t1\t1\t1\t1\t0\t0\t0\t{cpu}\n")


def test_stage_times_sum_each_rules_jobs_slowest_first(tmp_path):
    root = tmp_path / "results/benchmarks"
    bench(root / "track/P01/t1/front.tsv", 2.0, 1.5)
    bench(root / "track/P01/t1/left.tsv", 3.0, 2.5)
    bench(root / "merged_bank.tsv", 1.0, 0.5)
    (root / "empty.tsv").write_text("")  # a killed job's stub: ignored
    times = stage_times(root)
    assert [(t.rule, t.jobs, t.wall_s, t.cpu_s) for t in times] == [
        ("track", 2, 5.0, 4.0),
        ("merged_bank", 1, 1.0, 0.5),
    ]


def test_summary_counts_products_and_names_the_report(tmp_path, capsys):
    results = tmp_path / "results"
    for path in ("P01/motion/t1.xml", "P01/vtu/0-19/t1_1.xml", "P01/bank.xml",
                 "bank/merged.xml", "synth/merged/vtu/map.xml"):  # fmt: skip
        (results / path).parent.mkdir(parents=True, exist_ok=True)
        (results / path).write_text("<x/>")
    bench(results / "benchmarks/synth/merged.tsv", 1.2, 1.0)
    text = summary(tmp_path)
    assert "1 takes in 3D, 1 VTUs, 1 speaker banks" in text and "1 synthesized tracks" in text
    assert "no report yet" in text and "synth 1 s (1)" in text
    (results / "report.html").write_text("<html/>")
    assert main(["summary", str(tmp_path)]) == 0
    assert f"report: {results / 'report.html'}" in capsys.readouterr().out
