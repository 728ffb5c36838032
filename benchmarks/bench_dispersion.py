"""Dispersion speed: 1000 dispersed flights of vehicles/hpr_k650.yaml, launch to impact.

Target (issue 9): 1000 flights in under 5 s on the project's 2-core machine. Prints
flights per second in-process and on a Dask LocalCluster of two worker processes,
the coefficient table and drag grid built once beforehand (not timed), and the
batch-vs-single apogee differences of the four example vehicles. Nothing is asserted.

Run: python benchmarks/bench_dispersion.py [N]
"""

import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:

    import pandas as pd

    from aerorep.flight import fly_prepared
    from aerorep.flight.batch import BatchCases, fly_batch
    from aerorep.io.vehicle_yaml import load_vehicle
    from aerorep.studies.dispersion import prepare_dispersion, run_dispersion

    n = int(sys.argv[1]) if len(sys.argv) > 1 else 1000
    print("batch vs single flight, nominal, rail to apogee:")
    for name in ("model_rocket", "hpr_k650", "sounding_rocket_m4", "chapter14_fig14_8"):
        v = load_vehicle(ROOT / "vehicles" / f"{name}.yaml")
        tables = prepare_dispersion(v)
        single = fly_prepared(tables.prepared).summary()["apogee_m"]
        batch = fly_batch(tables, BatchCases.nominal(v, 1), descent="none")["apogee_m"][0]
        print(f"  {name:20s} single {single:12.2f} m  batch {batch:12.2f} m  "
              f"diff {100 * (batch / single - 1):+.4f} %")

    vehicle = load_vehicle(ROOT / "vehicles" / "hpr_k650.yaml")  # its own dispersion: block
    tables = prepare_dispersion(vehicle)
    for descent in ("ballistic", "parachute"):
        t0 = time.perf_counter()
        local = run_dispersion(vehicle, n, seed=0, tables=tables, descent=descent)
        dt = time.perf_counter() - t0
        print(f"in-process, {descent:9s}: {n} flights in {dt:6.2f} s = {n / dt:7.1f} flights/s")
    from dask.distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=":0") as cluster, Client(cluster) as client:
        client.run(lambda: __import__("aerorep.flight.batch"))  # warm the workers' imports
        run_dispersion(vehicle, 50, seed=0, tables=tables, scheduler=client, chunk_size=25)
        for descent in ("ballistic", "parachute"):
            t0 = time.perf_counter()
            remote = run_dispersion(vehicle, n, seed=0, tables=tables, scheduler=client,
                                    chunk_size=max(n // 8, 1), descent=descent)
            dt = time.perf_counter() - t0
            print(f"LocalCluster(2 processes), {descent:9s}: {n} flights in {dt:6.2f} s = "
                  f"{n / dt:7.1f} flights/s")
    pd.testing.assert_frame_equal(local.to_frame(), remote.to_frame())
    print("in-process and cluster results identical")


if __name__ == "__main__":
    main()
