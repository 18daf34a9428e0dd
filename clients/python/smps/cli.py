"""smps-ctl: drive smps-service from the shell.

    smps-ctl [--lcm-url URL] [--prefix P] [--timeout S] [--key-file F] [--no-auth]
             [--run RUN_ID] COMMAND ...

Commands that act on a run (pause, resume, stop, set, step, cancel, wall,
snapshot, checkpoint) name it: --run, else the run the service's status shows when
smps-ctl starts. Exits 0 on success; 1 with the service's message when it
refuses a command or a run fails; 3 when no service answers within the
timeout; 2 for usage (and a key file that cannot be used).
"""

import argparse
import csv
import json
import os
import signal
import sys
import time
from typing import List, Optional

from .errors import KeyFileError, NoReplyError, ServiceError

EXIT_REFUSED = 1
EXIT_USAGE = 2
EXIT_NO_SERVICE = 3


def _vector(text: str) -> List[float]:
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected numbers separated by commas, got {text!r}") from None
    if not 1 <= len(values) <= 3:
        raise argparse.ArgumentTypeError(f"expected 1 to 3 components, got {text!r}")
    return values


def _add_publish_arguments(parser: argparse.ArgumentParser) -> None:
    cadence = parser.add_mutually_exclusive_group()
    cadence.add_argument("--every-steps", type=int, help="publish a frame every N steps")
    cadence.add_argument("--every-sim-seconds", type=float, help="publish a frame every T simulated seconds")
    cadence.add_argument("--every-output", action="store_const", const=True,
                         help="publish a frame at each output interval (the default)")
    parser.add_argument("--fields", help="frame fields, e.g. x,y,u,v,p")
    parser.add_argument("--float64", action="store_true", help="publish frames in double precision")
    parser.add_argument("--no-frames", action="store_true", help="publish status and diagnostics only")
    parser.add_argument("--max-frame-rate", type=float, help="most frames per second of wall time")


def _publish_options(args) -> Optional[dict]:
    options = {
        "every_steps": args.every_steps,
        "every_sim_seconds": args.every_sim_seconds,
        "every_output": args.every_output,
        "fields": args.fields,
        "precision": "FLOAT64" if args.float64 else None,
        "frames": False if args.no_frames else None,
        "max_frame_rate": args.max_frame_rate,
    }
    options = {k: v for k, v in options.items() if v is not None}
    return options or None


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="smps-ctl", description="Drive smps-service over LCM.")
    parser.add_argument("--lcm-url", help="LCM URL (default: $LCM_DEFAULT_URL or udpm://239.255.76.67:7667?ttl=0)")
    parser.add_argument("--prefix", default="SMPS", help="channel prefix of the service (default SMPS)")
    parser.add_argument("--timeout", type=float, default=10.0,
                        help="seconds to wait for a reply (default 10); a step's must cover the step")
    parser.add_argument("--key-file", help="the shared key (default: $SMPS_KEY_FILE or ~/.config/smps/bus.key)")
    parser.add_argument("--no-auth", action="store_true",
                        help="send commands without a MAC (a service started with --no-auth)")
    parser.add_argument("--run", dest="run_id", metavar="RUN_ID",
                        help="the run a command acts on (default: the service's current run)")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    sub.add_parser("ping", help="check that a service answers")

    p = sub.add_parser("status", help="print the service's status")
    p.add_argument("--json", action="store_true", help="as JSON")

    p = sub.add_parser("start", help="start a run from a scene file")
    p.add_argument("scene", help="a scene file (protobuf text)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="FIELD=VALUE",
                   help="override a scene field by its protobuf path (repeatable)")
    p.add_argument("--lockstep", action="store_true", help="advance only on step commands")
    p.add_argument("--replace", action="store_true", help="stop a run in progress and start this one")
    p.add_argument("--record-dir", help="write run.json, diagnostics.csv and frames here")
    p.add_argument("--service-path", action="store_true",
                   help="send the path for the service to read instead of the file's contents")
    p.add_argument("--wait", action="store_true", help="wait until the run is over; non-zero if it fails")
    p.add_argument("--wait-timeout", type=float, default=24 * 3600.0, help="seconds --wait waits at most")
    _add_publish_arguments(p)

    sub.add_parser("pause", help="pause the run")
    sub.add_parser("resume", help="resume a paused run")
    p = sub.add_parser("stop", help="stop the run")
    p.add_argument("--reason", help="recorded as the run's reason")

    p = sub.add_parser("set", help="change parameters of the run between steps")
    p.add_argument("--gravity", type=_vector, metavar="GX,GY[,GZ]")
    p.add_argument("--viscosity", type=float, help="kinematic viscosity (m^2/s)")
    p.add_argument("--courant", type=float)
    p.add_argument("--max-dt", type=float)
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="FIELD=VALUE",
                   help="e.g. numerics.surface_beta=0.95 (repeatable)")
    _add_publish_arguments(p)

    p = sub.add_parser("step", help="lockstep: advance and print time and wall forces")
    p.add_argument("steps", nargs="?", type=int, help="number of steps (default 1)")
    p.add_argument("--until", type=float, help="advance to this simulated time instead")

    sub.add_parser("cancel", help="end the step in progress (its reply comes CANCELLED)")

    p = sub.add_parser("wall", help="set the velocity of a wall group (from the next step on)")
    p.add_argument("group")
    p.add_argument("velocity", type=_vector, metavar="VX,VY[,VZ]")

    sub.add_parser("snapshot", help="publish a full frame now")

    p = sub.add_parser("checkpoint", help="write the run's checkpoint (DIR/checkpoint.smps below --record-root)")
    p.add_argument("dir", nargs="?", help="folder below the service's --record-root (default: the run's record_dir)")

    p = sub.add_parser("restore", help="start a run from DIR/checkpoint.smps, continuing where it was written")
    p.add_argument("dir", help="folder below the service's --record-root that holds checkpoint.smps")
    p.add_argument("--lockstep", action="store_true", help="advance only on step commands")
    p.add_argument("--replace", action="store_true", help="stop the run in progress")
    p.add_argument("--record-dir", help="continue the run's recording in this folder (below --record-root)")
    _add_publish_arguments(p)

    p = sub.add_parser("watch", help="print status lines (and log lines) as they come")
    p.add_argument("--log", action="store_true", help="print the service's log lines too")
    p.add_argument("--frames", action="store_true", help="print a line per frame received")
    p.add_argument("--until-finished", action="store_true", help="return when the run is over")
    p.add_argument("--duration", type=float, help="seconds to watch")

    p = sub.add_parser("record", help="record the service's channels into an LCM log (.lcm)")
    p.add_argument("output", help="the .lcm file to write")
    p.add_argument("--duration", type=float, help="seconds to record")
    p.add_argument("--until-finished", action="store_true", help="stop once the run is over")

    p = sub.add_parser("plot", help="plot a diagnostics column against another into a PNG")
    p.add_argument("source", nargs="+", help=".lcm logs, diagnostics.csv files or run folders")
    p.add_argument("-x", default="t_star", help="column on the x axis (default t_star)")
    p.add_argument("-y", default="D_over_D0", help="column on the y axis (default D_over_D0)")
    p.add_argument("-o", "--output", default="plot.png", help="the PNG to write (default plot.png)")
    return parser


def _client(args, frames: bool = False, attach: bool = False, **kwargs):
    """A client; with `attach`, acting on --run or on the service's current run."""
    from .client import Client

    client = Client(args.lcm_url, args.prefix, timeout=args.timeout, frames=frames, key_file=args.key_file,
                    auth=False if args.no_auth else None, **kwargs)
    if attach:
        try:
            client.attach(args.run_id)
        except BaseException:
            client.close()
            raise
    return client


def _state(status) -> str:
    from .messages import state_name

    return state_name(status.state)


def _status_line(status) -> str:
    line = (f"{_state(status):<16} run={status.run_id or '-'} step={status.step} t={status.time:.6g}"
            f" dt={status.dt:.3g} steps/s={status.steps_per_second:.1f}"
            f" ppe={status.ppe_iterations} res={status.ppe_residual:.2g}"
            f" frames={status.frames_published} dropped={status.frames_dropped}")
    if status.reason:
        line += f" reason={status.reason!r}"
    return line


def _status_json(status) -> str:
    from google.protobuf import json_format

    return json.dumps(json_format.MessageToDict(status, preserving_proto_field_name=True), indent=2)


def _command_start(args) -> int:
    with _client(args) as client:
        reply = client.start(args.scene, args.overrides, lockstep=args.lockstep, replace=args.replace,
                             publish=_publish_options(args), record_dir=args.record_dir,
                             path_on_service=args.service_path)
        print(f"started {reply.run_id}")
        if not args.wait:
            return 0
        try:
            status = client.wait_until_finished(reply.run_id, timeout=args.wait_timeout)
        except ServiceError as error:
            print(f"smps-ctl: run {reply.run_id} {error.code.lower()}: {error.message}", file=sys.stderr)
            return EXIT_REFUSED
        print(f"finished {reply.run_id}: {status.step} steps, t = {status.time:g} s")
        return 0


def _command_restore(args) -> int:
    with _client(args) as client:
        reply = client.restore_checkpoint(args.dir, lockstep=args.lockstep, replace=args.replace,
                                          publish=_publish_options(args), record_dir=args.record_dir)
        c = reply.checkpoint
        print(f"restored {reply.run_id} from {c.path} at step={c.step} t={c.time:.9g}")
    return 0


def _command_set(args) -> int:
    with _client(args, attach=True) as client:
        client.set(gravity=args.gravity, viscosity=args.viscosity, courant=args.courant, max_dt=args.max_dt,
                   overrides=args.overrides, publish=_publish_options(args))
    print("ok")
    return 0


def _command_step(args) -> int:
    with _client(args, attach=True) as client:
        result = client.step(args.steps, args.until)
    forces = " ".join(f"{f.group}=({f.force.x:.6g},{f.force.y:.6g},{f.force.z:.6g})" for f in result.wall_forces)
    print(f"step={result.step} t={result.time:.9g} dt={result.dt:.3g} {forces}".rstrip())
    return 0


def _command_watch(args) -> int:
    stop_at = time.monotonic() + args.duration if args.duration else float("inf")
    printer = (lambda line: print(f"[{line.level}] {line.message}", flush=True)) if args.log else None
    with _client(args, frames=args.frames, log_handler=printer) as client:
        last_sequence = None
        while time.monotonic() < stop_at:
            status = client.status(timeout=args.timeout)
            if status.sequence != last_sequence:
                print(_status_line(status), flush=True)
                last_sequence = status.sequence
            for frame in client.take_frames():
                print(f"frame {frame.frame} step={frame.step} t={frame.time:.6g} count={frame.count}", flush=True)
            if args.until_finished and status.run_id and _state(status) in ("FINISHED", "FAILED", "STOPPED"):
                return EXIT_REFUSED if _state(status) == "FAILED" else 0
    return 0


def _command_record(args) -> int:
    import re

    from .lcm import EventLog, Lcm, default_url, with_receive_buffer
    from .messages import FINAL_STATES, Status, state_name

    url = with_receive_buffer(args.lcm_url or default_url())
    stop_at = time.monotonic() + args.duration if args.duration else float("inf")
    finished = []
    interrupted = []
    signal.signal(signal.SIGINT, lambda *_: interrupted.append(True))
    signal.signal(signal.SIGTERM, lambda *_: interrupted.append(True))
    status_channel = f"{args.prefix}_STATUS"
    events = 0
    with EventLog(args.output, "w") as log, Lcm(url) as bus:
        def write(channel, data, utime):
            nonlocal events
            log.write(channel, data, utime)
            events += 1
            if args.until_finished and channel == status_channel:
                status = Status()
                status.ParseFromString(data)
                if status.run_id and state_name(status.state) in FINAL_STATES:
                    finished.append(True)

        bus.subscribe(re.escape(args.prefix) + "_.*", write, queue_capacity=5000)
        while not interrupted and not finished and time.monotonic() < stop_at:
            bus.handle_timeout(0.1)
        bus.handle_for(0.3)  # what was already on its way
    print(f"recorded {events} events into {args.output}")
    return 0


def _read_table(source: str, x: str, y: str):
    from .recording import read_log

    if source.endswith(".lcm"):
        recording = read_log(source)
        for run_id in recording.run_ids():
            table = recording.diagnostics_table(run_id)
            if x in table and y in table:
                yield run_id, table[x], table[y]
        return
    path = os.path.join(source, "diagnostics.csv") if os.path.isdir(source) else source
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if rows and x in rows[0] and y in rows[0]:
        yield source, [float(r[x]) for r in rows], [float(r[y]) for r in rows]


def _command_plot(args) -> int:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(figsize=(6, 4))
    curves = 0
    for source in args.source:
        for label, xs, ys in _read_table(source, args.x, args.y):
            axes.plot(xs, ys, label=label)
            curves += 1
    if curves == 0:
        print(f"smps-ctl: no columns {args.x!r} and {args.y!r} in {' '.join(args.source)}", file=sys.stderr)
        return EXIT_REFUSED
    axes.set_xlabel(args.x)
    axes.set_ylabel(args.y)
    axes.grid(True, alpha=0.3)
    axes.legend()
    figure.tight_layout()
    figure.savefig(args.output, dpi=120)
    print(f"wrote {args.output}")
    return 0


ACTING = ("pause", "resume", "stop", "wall", "snapshot", "cancel", "checkpoint")


def _simple(args) -> int:
    with _client(args, attach=args.command in ACTING) as client:
        if args.command == "ping":
            reply = client.ping()
            print(f"pong from {reply.service_id} ({_state(reply)})")
        elif args.command == "status":
            status = client.status()
            print(_status_json(status) if args.json else _status_line(status))
        elif args.command == "pause":
            client.pause()
            print("paused")
        elif args.command == "resume":
            client.resume()
            print("resumed")
        elif args.command == "stop":
            client.stop(args.reason)
            print("stopped")
        elif args.command == "wall":
            client.set_wall_motion(args.group, args.velocity)
            print("ok")
        elif args.command == "snapshot":
            client.snapshot()
            print("ok")
        elif args.command == "checkpoint":
            c = client.save_checkpoint(args.dir)
            print(f"checkpoint {c.path}: step={c.step} t={c.time:.9g}, {c.bytes} bytes in "
                  f"{1e3 * c.write_seconds:.0f} ms")
        elif args.command == "cancel":
            reply = client.cancel()
            print(f"cancelled at step={reply.result.step} t={reply.result.time:.9g}")
    return 0


COMMANDS = {
    "start": _command_start,
    "set": _command_set,
    "restore": _command_restore,
    "step": _command_step,
    "watch": _command_watch,
    "record": _command_record,
    "plot": _command_plot,
}


def main(argv: Optional[List[str]] = None) -> int:
    args = _parser().parse_args(argv)
    try:
        return COMMANDS.get(args.command, _simple)(args)
    except ServiceError as error:
        print(f"smps-ctl: {args.command} refused: {error}", file=sys.stderr)
        return EXIT_REFUSED
    except NoReplyError as error:
        print(f"smps-ctl: {error}", file=sys.stderr)
        return EXIT_NO_SERVICE
    except (OSError, ValueError, KeyFileError) as error:
        print(f"smps-ctl: {error}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())
