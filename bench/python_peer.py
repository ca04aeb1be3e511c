#!/usr/bin/env python3
"""A Python/SciPy peer of nsnt-sim's ideal closed loop, for speed comparisons.

The same loop as `nsnt-sim SCENARIO.yaml --ideal`, written the way a
researcher would write it in Python: at each control period (rate_hz) the
cascade controller (reference generator, Samson or Kanayama outer loop,
J^-1 cascade of eq. (20)/(29), velocity scaling to the wheel limit) computes
the tractor command from the true state, and scipy.integrate.solve_ivp (RK45,
steps of at most 1 ms like the SIL's RK4) integrates the exact N-trailer
kinematics (eq. 5) over the period with the command held. Double precision
throughout, where the firmware computes in float, so its figures agree with
nsnt-sim's to a few percent, not to the bit.

Only the ideal mode's parts of a scenario are read (vehicle, model,
controller.rate_hz and outer_loop, reference, initial, duration); joint limits
and faults are not modelled.

  .venv/bin/python bench/python_peer.py scenarios/EA.yaml [--duration S] [--json]

It prints the wall time of the loop, the real-time factor, and the tracking
errors in the form of nsnt-sim's summary.json (position_final_m,
position_max_steady_m, position_rms_steady_m). bench/peer_ratio.py runs it
beside nsnt-sim and prints the speed ratio.
"""

import argparse
import json
import math
import sys
import time

import numpy as np
import yaml
from scipy.integrate import solve_ivp


def fail(message):
    """Exits with status 2 and message on stderr."""
    print(f"python_peer: {message}", file=sys.stderr)
    sys.exit(2)


def chain_of(trailers, key):
    """Returns [(L_m, Lh_m), ...] from a list of {L, Lh} maps; key names it in errors."""
    if not isinstance(trailers, list) or not trailers:
        fail(f"{key}: needs a list of {{L, Lh}} maps")
    try:
        return [(float(t["L"]), float(t["Lh"])) for t in trailers]
    except (KeyError, TypeError, ValueError) as e:
        fail(f"{key}: every entry needs numbers L and Lh ({e})")


class Reference:
    """The reference of the guidance segment: pose (theta, x, y) and twist (omega, v) at t."""

    def __init__(self, ref):
        self.kind = ref.get("kind")
        self.backward = ref.get("direction") == "backward"
        if self.kind == "lissajous":
            g = lambda k, d=0.0: float(ref.get(k, d))  # noqa: E731
            self.ax, self.ay, self.wx, self.wy = g("ax"), g("ay"), g("wx"), g("wy")
            self.px, self.py, self.cx, self.cy = g("px"), g("py"), g("cx"), g("cy")
        elif self.kind == "line":
            self.x0, self.y0 = float(ref.get("x0", 0.0)), float(ref.get("y0", 0.0))
            self.heading, self.speed = float(ref.get("heading", 0.0)), float(ref["speed"])
        else:
            fail(f"reference.kind: '{self.kind}' (the peer knows lissajous and line)")
        self.theta_last = 0.0

    def sample(self, t):
        """Returns (theta, x, y, omega, v) at t, the heading continued from the last sample."""
        if self.kind == "lissajous":
            phx, phy = self.wx * t + self.px, self.wy * t + self.py
            sx, sy = math.sin(phx), math.sin(phy)
            x, y = self.cx + self.ax * sx, self.cy + self.ay * sy
            dx, dy = self.ax * self.wx * math.cos(phx), self.ay * self.wy * math.cos(phy)
            ddx, ddy = -self.ax * self.wx * self.wx * sx, -self.ay * self.wy * self.wy * sy
        else:
            dx, dy = self.speed * math.cos(self.heading), self.speed * math.sin(self.heading)
            x, y, ddx, ddy = self.x0 + dx * t, self.y0 + dy * t, 0.0, 0.0
        speed2 = dx * dx + dy * dy
        speed = math.sqrt(speed2)
        theta = math.atan2(dy, dx) + (math.pi if self.backward else 0.0)
        theta += 2.0 * math.pi * round((self.theta_last - theta) / (2.0 * math.pi))
        self.theta_last = theta
        return theta, x, y, (dx * ddy - dy * ddx) / speed2, -speed if self.backward else speed


class Controller:
    """The cascade controller: outer loop, J^-1 cascade on the model chain, velocity scaling."""

    def __init__(self, scenario):
        ctrl = scenario.get("controller", {})
        self.rate_hz = float(ctrl.get("rate_hz", 100.0))
        outer = ctrl.get("outer_loop", {})
        self.law = outer.get("law", "samson")
        if self.law == "samson":
            self.k0, self.xi = float(outer["k0"]), float(outer["xi"])
        elif self.law == "kanayama":
            self.kx, self.ky, self.kth = float(outer["kx"]), float(outer["ky"]), float(outer["ktheta"])
        else:
            fail(f"controller.outer_loop.law: '{self.law}'")
        vehicle = scenario["vehicle"]
        model = scenario.get("model", {}).get("trailers") if isinstance(scenario.get("model"), dict) else None
        self.model = chain_of(model, "model.trailers") if model else chain_of(vehicle["trailers"], "vehicle.trailers")
        tractor = vehicle["tractor"]
        self.r = float(tractor["wheel_radius"])
        self.b = float(tractor["track_width"])
        self.w_max = float(tractor["max_wheel_speed"])
        self.ref = Reference(scenario["reference"])

    def wheels(self, t, beta, theta, x, y):
        """Returns (wheel_right, wheel_left) [rad/s] and the reference pose for the state at t."""
        th_r, x_r, y_r, w_r, v_r = self.ref.sample(t)
        e_th, ex, ey = th_r - theta, x_r - x, y_r - y
        c, s = math.cos(theta), math.sin(theta)
        along, across = ex * c + ey * s, -ex * s + ey * c
        if self.law == "samson":
            k = 2.0 * self.xi * math.sqrt(w_r * w_r + self.k0 * v_r * v_r)
            sinc = math.sin(e_th) / e_th if abs(e_th) > 1e-12 else 1.0
            w = w_r + self.k0 * v_r * across * sinc + k * e_th
            v = v_r * math.cos(e_th) + k * along
        else:
            w = w_r + v_r * self.ky * across + abs(v_r) * self.kth * math.sin(e_th)
            v = v_r * math.cos(e_th) + self.kx * along
        # u_{i-1} = J^-1(beta_i) u_i from the last trailer to the tractor.
        for (L, Lh), bi in zip(reversed(self.model), reversed(beta)):
            cb, sb = math.cos(bi), math.sin(bi)
            w, v = -L / Lh * cb * w + sb / Lh * v, L * sb * w + cb * v
        right = (v + w * 0.5 * self.b) / self.r
        left = (v - w * 0.5 * self.b) / self.r
        scale = max(1.0, abs(right) / self.w_max, abs(left) / self.w_max) if self.w_max > 0 else 1.0
        return right / scale, left / scale, (th_r, x_r, y_r)


def plant_rhs(chain):
    """Returns f(t, q, w0, v0) = dq/dt of eq. (5) for q = [beta_1..beta_N, theta_N, x_N, y_N]."""
    n = len(chain)

    def f(_t, q, w, v):
        dq = np.empty(n + 3)
        for i, (L, Lh) in enumerate(chain):
            c, s = math.cos(q[i]), math.sin(q[i])
            w_next, v_next = -Lh / L * c * w + s / L * v, Lh * s * w + c * v
            dq[i] = w - w_next
            w, v = w_next, v_next
        dq[n] = w
        dq[n + 1] = v * math.cos(q[n])
        dq[n + 2] = v * math.sin(q[n])
        return dq

    return f


def run(scenario, duration_s):
    """Runs the closed loop; returns (wall seconds of the loop, periods, errors dict)."""
    ctrl = Controller(scenario)
    chain = chain_of(scenario["vehicle"]["trailers"], "vehicle.trailers")
    n = len(chain)
    init = scenario.get("initial", {})
    beta0 = [float(b) for b in init.get("beta", [0.0] * n)]
    if len(beta0) != n:
        fail(f"initial.beta: {len(beta0)} angles for {n} trailers")
    off = init.get("pose_offset", {})
    th0, x0, y0, _, _ = Reference(scenario["reference"]).sample(0.0)
    q = np.array(beta0 + [th0 + float(off.get("theta", 0.0)), x0 + float(off.get("x", 0.0)),
                          y0 + float(off.get("y", 0.0))])
    f = plant_rhs(chain)
    period_s = 1.0 / ctrl.rate_hz
    step_s = period_s / max(1, math.ceil(1000.0 / ctrl.rate_hz - 1e-9))
    periods = int(round(duration_s * ctrl.rate_hz))
    steady_from_s = duration_s / 2.0
    e_steady = []
    e_final = 0.0
    start = time.perf_counter()
    for k in range(periods):
        t = k / ctrl.rate_hz
        right, left, (_, x_r, y_r) = ctrl.wheels(t, q[:n], q[n], q[n + 1], q[n + 2])
        e_final = math.hypot(x_r - q[n + 1], y_r - q[n + 2])
        if t >= steady_from_s:
            e_steady.append(e_final)
        w0 = ctrl.r * (right - left) / ctrl.b
        v0 = 0.5 * ctrl.r * (right + left)
        sol = solve_ivp(f, (t, t + period_s), q, method="RK45", max_step=step_s, rtol=1e-9, atol=1e-12,
                        args=(w0, v0))
        q = sol.y[:, -1]
    wall_s = time.perf_counter() - start
    e = np.array(e_steady) if e_steady else np.zeros(1)
    errors = {"position_final_m": e_final, "position_max_steady_m": float(e.max()),
              "position_rms_steady_m": float(math.sqrt(float(np.mean(e * e))))}
    return wall_s, periods, errors


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("scenario", help="scenario file, e.g. scenarios/EA.yaml")
    parser.add_argument("--duration", type=float, help="simulate S seconds instead of the scenario's duration")
    parser.add_argument("--json", action="store_true", help="print one JSON object instead of text")
    args = parser.parse_args()
    try:
        with open(args.scenario, encoding="utf-8") as fh:
            scenario = yaml.safe_load(fh)
    except (OSError, yaml.YAMLError) as e:
        fail(f"{args.scenario}: {e}")
    duration_s = args.duration if args.duration is not None else float(scenario["duration"])
    if not duration_s > 0:
        fail(f"--duration: must be > 0, got {duration_s}")
    wall_s, periods, errors = run(scenario, duration_s)
    simulated_s = periods / float(scenario.get("controller", {}).get("rate_hz", 100.0))
    result = {"scenario": args.scenario, "periods": periods, "wall_time_s": wall_s,
              "real_time_factor": simulated_s / wall_s, "errors": errors}
    if args.json:
        print(json.dumps(result))
    else:
        print(f"python peer  {args.scenario}: {periods} periods in {wall_s:.2f} s (x{simulated_s / wall_s:.1f} real time)")
        print(f"             final |e| {errors['position_final_m'] * 1e3:.4f} mm, steady max "
              f"{errors['position_max_steady_m'] * 1e3:.4f} mm")


if __name__ == "__main__":
    main()
