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

    # a participant's takes in one job (threads: takes rendered side by side): a job per take
    # was a DAG node and a submission per take; adding a take re-renders its participant
    rule simulate_takes:
        input:
            # each take's text and phones (the job looks them up: the DAG needs only take ids)
            script=resource(config["capture_script"]),
        output:
            raw=directory(f"{DATA}/{{participant}}/takes"),
            truth=directory(f"{TRUTH}/{{participant}}/takes"),
        log:
            log_path("simulate_takes", "{participant}"),
        benchmark:
            bench_path("simulate_takes", "{participant}")
        conda:
            ENV
        threads: 4
        resources:
            mem_mb=lambda w, threads: 500 + 500 * threads,
            runtime=lambda w: 2 + len(TAKES[w.participant]),
        params:
            takes=lambda w: TAKES[w.participant],
        script:
            "../../scripts/simulate_takes.py"

    rule simulate:
        input:
            simulated_outputs(),
