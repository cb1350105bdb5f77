"""What a command pays before and after its work, in one run:

- start: a fresh interpreter importing a module, with legible_il's two import guards
  (diffusers told not to load flax, qpsolvers' failing jaxopt probe skipped) beside the same
  import without them;
- exit: the same interpreter's exit after importing what ``legible-il eval`` imports, with the
  objects frozen out of the garbage collector first (what ``legible-il`` does) and without.

    uv run python benchmarks/bench_imports.py [--repeat 3]

Every ``legible-il`` command, LeRobot plugin and test subprocess pays the start once per
process; JAX is needed only by sbx's RL algorithms (``legible_il.rl``), which still load it.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time

MODULES = ("mink", "legible_il.datasets.generate", "legible_il.eval.evaluate")

# The baseline undoes both guards before anything heavy loads: diffusers' default (load flax
# when installed) and qpsolvers probing jaxopt through a JAX import.
WITHOUT = (
    "import os; os.environ['USE_FLAX'] = 'AUTO'; import legible_il, sys; "
    "sys.modules.pop('qpsolvers.solvers.jaxopt_osqp_', None); import {module}; "
    "print('jax' in sys.modules)"
)
WITH = "import legible_il, sys; import {module}; print('jax' in sys.modules)"
# The time from the end of the imports to the end of the process: the exit.
EXIT = (
    "import sys, time, gc; import legible_il.eval.evaluate; {freeze}"
    "print(time.time(), file=sys.stderr)"
)


def _seconds(code: str) -> tuple[float, bool]:
    """Wall time of a fresh interpreter running ``code``, and whether it loaded JAX."""
    t0 = time.perf_counter()
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    ).stdout
    return time.perf_counter() - t0, out.strip().endswith("True")


def _exit_seconds(freeze: bool) -> float:
    code = EXIT.format(freeze="gc.freeze(); " if freeze else "")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return time.time() - float(out.stderr.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(
        description="Start-up cost of a command, with and without the import guards."
    )
    parser.add_argument("--repeat", type=int, default=3, help="imports of each, median kept")
    args = parser.parse_args()
    for module in MODULES:
        row = {}
        for name, code in (("without", WITHOUT), ("with", WITH)):
            runs = [_seconds(code.format(module=module)) for _ in range(args.repeat)]
            row[name] = (statistics.median(t for t, _ in runs), runs[-1][1])
        (base, base_jax), (guarded, jax) = row["without"], row["with"]
        print(
            f"{module:32} without guards {base:5.2f} s (JAX {base_jax}), "
            f"with {guarded:5.2f} s (JAX {jax}); ratio with/without {guarded / base:.2f}"
        )
    thawed = statistics.median(_exit_seconds(False) for _ in range(args.repeat))
    frozen = statistics.median(_exit_seconds(True) for _ in range(args.repeat))
    print(
        f"{'exit after eval imports':32} as is {thawed:5.2f} s, frozen {frozen:5.2f} s; "
        f"ratio frozen/as is {frozen / thawed:.2f}"
    )


if __name__ == "__main__":
    main()
