#!/usr/bin/python3
"""A grain settling onto the bottom wall at low Stokes number comes to rest
without bouncing, through fix ibm/fluid, the contact model and fix
lubrication (wall_impact.in, released h D above the wall, run on for --hold
fluid steps once it rests).

Checks:
- no NaN, St = rho_p U_in D / (9 mu) below 10 (no rebound in the experiments);
- the vertical velocity never reverses above the threshold: the largest
  upward speed is below --threshold (1 %) of the impact speed U_in, and once
  the grain has touched the wall its gap never exceeds eta_e again;
- the gap settles to the rest value of eq. (7) with the hydrodynamic force at
  rest equal to the buoyancy: gap = -(m - m_f) g / k_n, with k_n = m (pi^2 +
  ln^2 e_max) / t_c^2 (the wall pair's m* = m), i.e. -(1 - rho/rho_p) g t_c^2 /
  (pi^2 + ln^2 e_max), a fraction 6.3e-7 of D, well inside the roughness
  length eta_e = 1e-4 D: the mean gap from 200 t_c after the first contact
  (the contact spring's oscillation, damped by e_max per period 2 t_c, has
  decayed 1e6-fold) to the end within --tolerance (2 %) of it, and its spread
  there below 1 % of it.
"""
import math
import sys
import tempfile

import numpy as np

import wet_impact


def main():
    p = wet_impact.scene_arguments()
    p.add_argument("--ratio", type=float, default=7.84)
    p.add_argument("--mu", type=float, default=1.0)
    p.add_argument("--h-D", type=float, default=1.5)
    p.add_argument("--hold", type=int, default=30)
    p.add_argument("--threshold", type=float, default=0.01)
    p.add_argument("--tolerance", type=float, default=0.02)
    args = p.parse_args()
    with tempfile.TemporaryDirectory() as work:
        data, wall, _ = wet_impact.run(args.driver, work, args.ratio, args.mu, args.h_D, args.res, args.np,
                                       args.mpiexec, [("L_D", args.L_D), ("H_D", args.H_D), ("hold", args.hold)])
    r = wet_impact.analyse(data, args.ratio, args.mu)  # raises on NaN
    t, gap, vy = data[:, 0], data[:, 1], data[:, 2]
    eta_e = 2e-4 * 0.5 * wet_impact.D
    t_c = 2.5e-3 * math.sqrt(wet_impact.D / wet_impact.G)  # paper_parameters.in
    rest = -(1 - 1 / args.ratio) * wet_impact.G * t_c**2 / (math.pi**2 + math.log(wet_impact.E_MAX)**2)
    up = max(0.0, vy.max())
    first = np.where(gap < 0)[0]
    regap = gap[first[0]:].max() if len(first) else None
    tail = gap[t >= t[first[0]] + 200 * t_c] if len(first) else gap[-1:]
    if len(tail) < 10:
        sys.exit(f"FAILED: the run ends {t[-1] - t[first[0]]:.3g} s after the first contact, too early (--hold)")
    print(f"rho_p/rho = {args.ratio:g}, mu = {args.mu:g} Pa s, h = {args.h_D:g} D, D/dx = {args.res:g}, "
          f"{args.np} rank(s), {wall:.0f} s: U_in = {r['u_in']:.4f} m/s, St = {r['St']:.2f}")
    print(f"largest upward speed {up:.3g} m/s = {up / r['u_in']:.3g} U_in (threshold {args.threshold:g}); "
          f"largest gap after the first contact {regap if regap is None else f'{regap:.3g}'} m (eta_e {eta_e:.3g} m)")
    print(f"rest gap from 200 t_c after contact: {tail.mean():.5g} m (spread {np.ptp(tail):.3g} m), eq. (7): {rest:.5g} m")
    failures = []
    if r["St"] >= 10:
        failures.append(f"St = {r['St']:.2f} is not low (>= 10)")
    if up > args.threshold * r["u_in"]:
        failures.append(f"the grain moved up at {up:.3g} m/s")
    if regap is None:
        failures.append("the grain never reached the wall")
    elif regap > eta_e:
        failures.append(f"the grain left the wall after touching it (gap {regap:.3g} m)")
    if abs(tail.mean() / rest - 1) > args.tolerance or np.ptp(tail) > 0.01 * abs(rest):
        failures.append(f"rest gap {tail.mean():.5g} m (spread {np.ptp(tail):.3g}) instead of {rest:.5g} m")
    if failures:
        sys.exit("FAILED: " + "; ".join(failures))


if __name__ == "__main__":
    main()
