# The capture simulator: renders the study's raw input (and ground truth beside it) when
# simulate.enabled is true. A real study leaves it off and brings its own data_dir.


if config["simulate"]["enabled"]:

    rule simulate_calibration:
        output:
            raw=directory(f"{DATA}/{{participant}}/calibration"),
            participant=f"{DATA}/{{participant}}/participant.yaml",
            cameras=f"{TRUTH}/{{participant}}/cameras.yaml",
            views=f"{TRUTH}/{{participant}}/calibration.yaml",
            speaker=f"{TRUTH}/{{participant}}/speaker.yaml",
        log:
            log_path("simulate_calibration", "{participant}"),
        benchmark:
            bench_path("simulate_calibration", "{participant}")
        conda:
            ENV
        threads: 1
        resources:
            mem_mb=1000,
            runtime=30,
        params:
            truth_dir=lambda w: f"{TRUTH}/{w.participant}",
        script:
            "../../scripts/simulate_calibration.py"

    # each take's text and phones, looked up once per take id (not searched per job)
    TAKE_SPECS = {
        t: take_spec(config, t) for t in {t for ts in TAKES.values() for t in ts}
    }

    rule simulate_take:
        output:
            raw=directory(f"{DATA}/{{participant}}/takes/{{take}}"),
            truth=directory(f"{TRUTH}/{{participant}}/takes/{{take}}"),
        log:
            log_path("simulate_take", "{participant}", "{take}"),
        benchmark:
            bench_path("simulate_take", "{participant}", "{take}")
        conda:
            ENV
        threads: 1
        resources:
            mem_mb=1000,
            runtime=30,
        params:
            spec=lambda w: TAKE_SPECS[w.take],
        script:
            "../../scripts/simulate_take.py"

    rule simulate:
        input:
            simulated_outputs(),
