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
            spec=lambda w: take_spec(config, w.take),
        script:
            "../../scripts/simulate_take.py"

    rule simulate:
        input:
            simulated_outputs(),
