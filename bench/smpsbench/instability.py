"""When a run has gone unstable, and what gave way first.

Criteria, checked at every output (so the time to failure is known to one output interval; a failure
that smps-run itself detects is known to the step):
  nan       a non-finite position, velocity or pressure (smps-run's own check) or diagnostic
  collapse  two particles closer than PAIR_FRACTION l0
  escape    a particle out of the domain (smps-run's own check), or a fluid particle through a wall:
            its centre past the wall's first particle row, i.e. more than l0 / 2 beyond the wetted face
  energy    kinetic energy above an allowance, in a case that must not gain energy
  blow-up   smps-run stopped because the time step fell below min_dt (speeds without bound) or the
            pressure solve diverged
"""

import math
import os

import numpy as np

# At 0.1 l0 the rational kernel re/r - 1 (re = 2.1 l0) is 20: one such pair outweighs the whole
# lattice neighbourhood (n0 = 6.54 for re = 2.1 l0 in 2D) three times, so the pair is in effect one
# particle. Runs that survive keep their closest pairs far above it (VALIDATION.md lists the figure).
PAIR_FRACTION = 0.1


def classify_failure(reason):
    r = (reason or "").lower()
    if "non-finite" in r or "nan" in r:
        return "nan"
    if "left the domain" in r:
        return "escape"
    if "min_dt" in r:
        return "blow-up (dt below min_dt)"
    if "pcg" in r or "cholmod" in r or "converge" in r:
        return "blow-up (pressure solve failed)"
    return "failed: " + reason if reason else "failed"


def _frames(out_dir):
    index = os.path.join(out_dir, "frames", "index.csv")
    if not os.path.exists(index):
        return []
    idx = np.genfromtxt(index, delimiter=",", names=True, ndmin=1)
    out = []
    for frame, t in zip(idx["frame"], idx["time"]):
        out.append((float(t), os.path.join(out_dir, "frames", f"frame_{int(frame):06d}.csv")))
    return out


def first_wall_crossing(out_dir, walls, l0):
    """walls: list of (axis, face, side, (lo, hi) along the other axis) with side -1 for a face whose solid lies
    below `face` along `axis`, +1 above. Returns the first frame time with a fluid particle through, or None."""
    if not walls:
        return None
    for t, path in _frames(out_dir):
        if not os.path.exists(path):
            continue
        d = np.genfromtxt(path, delimiter=",", names=True, ndmin=1)
        if d.size == 0:
            continue
        fluid = d["kind"] == 0 if "kind" in d.dtype.names else np.ones(d.size, bool)
        xy = (d["x"][fluid], d["y"][fluid])
        for axis, face, side, (lo, hi) in walls:
            along = xy[1 - axis]
            across = xy[axis]
            within = (along >= lo) & (along <= hi)
            beyond = (across < face - 0.5 * l0) if side < 0 else (across > face + 0.5 * l0)
            if np.any(within & beyond):
                return t
    return None


def evaluate(result, l0, energy_limit=None, walls=None, energy_label=""):
    """First failure of a stress run: dict(time, what, survived, ...). energy_limit(ke0) -> KE allowance."""
    diag = result.diagnostics
    t = np.array(diag.get("time", []))
    events = []
    if len(t):
        for name in ("kinetic_energy", "max_speed", "min_pair_distance"):
            v = np.array(diag.get(name, []))
            bad = ~np.isfinite(v)
            if name == "min_pair_distance":
                bad &= ~np.isposinf(v)  # a lone particle has no pair: +inf is not a failure
            if bad.any():
                events.append((t[np.argmax(bad)], "nan"))
                break
        mpd = np.array(diag.get("min_pair_distance", []))
        low = mpd[1:] < PAIR_FRACTION
        if low.any():
            events.append((t[1:][np.argmax(low)], f"collapse (pair < {PAIR_FRACTION:g} l0)"))
        ke = np.array(diag.get("kinetic_energy", []))
        if energy_limit is not None and len(ke):
            limit = energy_limit(ke[0])
            high = ke > limit
            if high.any():
                events.append((t[np.argmax(high)], f"energy ({energy_label})"))
    crossing = first_wall_crossing(result.out_dir, walls, l0) if walls else None
    if crossing is not None:
        events.append((crossing, "escape (through a wall)"))
    sim_time = result.run_json.get("sim_time", float(t[-1]) if len(t) else 0.0)
    if result.status == "failed":
        events.append((sim_time, classify_failure(result.reason)))
    elif result.status in ("timeout", "bad_input"):
        events.append((sim_time, result.status))
    events.sort(key=lambda e: e[0])
    mpd = np.array(diag.get("min_pair_distance", [math.inf]))
    ke = np.array(diag.get("kinetic_energy", [0.0]))
    summary = {
        "status": result.status, "reason": result.reason, "sim_time": sim_time,
        "steps": result.run_json.get("steps", 0), "wall_seconds": result.run_json.get("wall_seconds", float("nan")),
        "min_pair_distance": float(np.min(mpd[1:])) if len(mpd) > 1 else float("nan"),
        "ke_max_over_ke0": float(np.max(ke) / ke[0]) if len(ke) and ke[0] > 0 else float("nan"),
        "ke_max": float(np.max(ke)) if len(ke) else float("nan"),
        "events": [{"time": float(a), "what": b} for a, b in events],
    }
    if events:
        summary.update({"survived": False, "failure_time": float(events[0][0]), "failed_first": events[0][1]})
    else:
        summary.update({"survived": True, "failure_time": None, "failed_first": ""})
    return summary


def stop_watch(l0, energy_limit=None):
    """A runner watch that stops a run at the first collapse, NaN or energy failure seen in diagnostics.csv."""
    def watch(out_dir):
        path = os.path.join(out_dir, "diagnostics.csv")
        try:
            with open(path) as f:
                header = f.readline().strip().split(",")
                lines = f.read().splitlines()
        except OSError:
            return False
        if len(lines) < 2:
            return False
        try:
            i_ke, i_mpd = header.index("kinetic_energy"), header.index("min_pair_distance")
            first = [float(v) for v in lines[0].split(",")]
            ke0 = first[i_ke]
            for line in lines[1:]:
                row = line.split(",")
                if len(row) != len(header):
                    continue
                ke, mpd = float(row[i_ke]), float(row[i_mpd])
                if not math.isfinite(ke) or mpd < PAIR_FRACTION:
                    return True
                if energy_limit is not None and ke > energy_limit(ke0):
                    return True
        except (ValueError, IndexError):
            return False
        return False
    return watch

