"""Medians of Google Benchmark JSON files: time, ns per particle, GB/s."""
import json
import sys


def main(paths):
    print(f"{'benchmark':44s} {'median time':>12s} {'ns/particle':>12s} {'GB/s':>8s}")
    for path in paths:
        with open(path) as f:
            data = json.load(f)
        for b in data["benchmarks"]:
            if b.get("aggregate_name") != "median":
                continue
            name = b["run_name"].replace("/real_time", "")
            time = f"{b['real_time']:.3f} {b['time_unit']}"
            ns = f"{b['s_per_particle'] * 1e9:.1f}" if "s_per_particle" in b else ""
            gbs = f"{b['bytes_per_second'] / 1e9:.2f}" if "bytes_per_second" in b else ""
            print(f"{name:44s} {time:>12s} {ns:>12s} {gbs:>8s}")


if __name__ == "__main__":
    main(sys.argv[1:])
