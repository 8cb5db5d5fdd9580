#!/usr/bin/python3
"""A model of the multigrid fluid solver on many ranks, from measured numbers.

Usage: /usr/bin/python3 bench/scaling_model.py [--cells 512] [--ranks 64]
       [--us-per-cell-wu 1.3] [--wu-per-cycle 2.9] [--cycles 66]
       [--cycle-growth 1.0] [--latency-us 2] [--bandwidth-gb-s 5]
       [--bytes-per-cell 1600]

Per cycle, per rank holding b^3 cells (b = cells / ranks^(1/3)):
  compute   = b^3 * us_per_cell_wu * wu_per_cycle
  halo      = sum over the levels l (b_l = b / 2^l, down to two cells a rank a
              direction) of exchanges_per_level * (6 faces * latency
              + 6 * 2 layers * b_l^2 * 4 values * 8 B / bandwidth)
  reduction = 2 log2(ranks) latency (the residual norms, once a cycle)
and the cycles of the whole solve grow by `cycle_growth` per doubling of the
subdomains along a direction (the AF-ADI lines cut at subdomain boundaries;
measured from 1 to 2 ranks by bench/strong_scaling.sh). The defaults are the
measured ones of this machine (docs/cost.md, "Strong scaling"):
1.3 us per cell and work unit and 2.9 work units a cycle on the 32^3 cube
cavity (66 cycles to a drop of 1e-8), 1.6 kB a cell (the memory model of
`lcefsi check`); latency and bandwidth are those of a commodity InfiniBand
network, assumed, not measured. Prints the time per cycle split into its
parts, the parallel efficiency against one rank's compute, and the memory a
rank needs.
"""
import argparse
import math

a = argparse.ArgumentParser(description=__doc__.splitlines()[0])
a.add_argument("--cells", type=int, default=512, help="cells per direction")
a.add_argument("--ranks", type=int, default=64)
a.add_argument("--us-per-cell-wu", type=float, default=1.3)
a.add_argument("--wu-per-cycle", type=float, default=2.9)
a.add_argument("--cycles", type=float, default=66.0)
a.add_argument("--cycle-growth", type=float, default=1.0)
a.add_argument("--latency-us", type=float, default=2.0)
a.add_argument("--bandwidth-gb-s", type=float, default=5.0)
a.add_argument("--bytes-per-cell", type=float, default=1600.0)
a.add_argument("--exchanges-per-level", type=float, default=4.0,
               help="ghost exchanges a level a cycle: V(1,1) smoothing, "
               "the restriction's residual and the prolongation")
o = a.parse_args()

p_dir = round(o.ranks ** (1.0 / 3.0))
if p_dir ** 3 != o.ranks:
    raise SystemExit(f"scaling_model: --ranks {o.ranks} is not a cube")
b = o.cells // p_dir
compute = b ** 3 * o.us_per_cell_wu * 1e-6 * o.wu_per_cycle
halo = 0.0
levels = 0
bl = b
while bl >= 2:
    msg = 6 * 2 * bl * bl * 4 * 8.0
    halo += o.exchanges_per_level * (6 * o.latency_us * 1e-6
                                     + msg / (o.bandwidth_gb_s * 1e9))
    levels += 1
    bl //= 2
reduction = 2 * math.log2(max(o.ranks, 2)) * o.latency_us * 1e-6
per_cycle = compute + halo + reduction
cycles = o.cycles * o.cycle_growth ** math.log2(p_dir)
serial = o.cells ** 3 * o.us_per_cell_wu * 1e-6 * o.wu_per_cycle * o.cycles
total = per_cycle * cycles
print(f"{o.cells}^3 cells on {o.ranks} ranks ({p_dir}^3), {b}^3 cells a rank, "
      f"{levels} levels")
print("| part | per cycle [s] | share |")
print("|---|---|---|")
for name, t in (("compute", compute), ("halo exchange", halo),
                 ("residual norms", reduction)):
    print(f"| {name} | {t:.4g} | {100 * t / per_cycle:.1f} % |")
print(f"cycles {cycles:.0f}: solve {total:.1f} s against {serial:.0f} s on one "
      f"rank (if it fitted): speed-up {serial / total:.1f}, efficiency "
      f"{100 * serial / total / o.ranks:.0f} %")
print(f"memory: {o.bytes_per_cell * b ** 3 / 2 ** 30:.2f} GiB a rank, "
      f"{o.bytes_per_cell * o.cells ** 3 / 2 ** 30:.0f} GiB in all")
