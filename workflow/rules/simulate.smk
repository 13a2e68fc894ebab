# The capture simulator: renders the study's raw input (and ground truth beside it) when
# simulate.enabled is true. A real study leaves it off and brings its own data_dir.


def simulated_outputs():
    if not config["simulate"]["enabled"]:
        return []
    outputs = []
    for p in PARTICIPANTS:
        outputs += [f"{DATA}/{p}/calibration", f"{DATA}/{p}/participant.yaml"]
        outputs += [f"{DATA}/{p}/takes/{t}" for t in TAKES[p]]
    return outputs


if config["simulate"]["enabled"]:

    rule simulate_calibration:
        output:
            raw=directory(f"{DATA}/{{participant}}/calibration"),
            participant=f"{DATA}/{{participant}}/participant.yaml",
            cameras=f"{TRUTH}/{{participant}}/cameras.yaml",
            views=f"{TRUTH}/{{participant}}/calibration.yaml",
            speaker=f"{TRUTH}/{{participant}}/speaker.yaml",
        params:
            truth_dir=lambda w: f"{TRUTH}/{w.participant}",
        log:
            log_path("simulate_calibration", "{participant}"),
        benchmark:
            bench_path("simulate_calibration", "{participant}")
        threads: 1
        resources:
            mem_mb=1000,
            runtime=30,
        script:
            "../../scripts/simulate_calibration.py"

    rule simulate_take:
        output:
            raw=directory(f"{DATA}/{{participant}}/takes/{{take}}"),
            truth=directory(f"{TRUTH}/{{participant}}/takes/{{take}}"),
        params:
            spec=lambda w: take_spec(config, w.take),
        log:
            log_path("simulate_take", "{participant}", "{take}"),
        benchmark:
            bench_path("simulate_take", "{participant}", "{take}")
        threads: 1
        resources:
            mem_mb=1000,
            runtime=30,
        script:
            "../../scripts/simulate_take.py"

    rule simulate:
        input:
            simulated_outputs(),
