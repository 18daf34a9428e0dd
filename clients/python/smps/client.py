"""The client API of smps-service.

    with Client() as c:
        c.start("scenes/droplet_impact.pbtxt", overrides=["numerics.method=MPS"])
        for frame in c.frames(timeout=10):
            ...
        c.wait_for_state("FINISHED", timeout=600)

Every command is sent with a fresh request id and re-sent with the same id
until its reply arrives (UDP may lose a datagram; the service answers a
repeated id with its first reply instead of executing it twice). A refused
command raises ServiceError with the service's code and message; silence past
the timeout raises NoReplyError.

On a bus that other hosts can reach (every udpm URL), each command carries
the time it was sent and a MAC made with the shared key (key_file, else
$SMPS_KEY_FILE or ~/.config/smps/bus.key, made if missing), and replies
whose MAC does not check are ignored (docs/SERVICE.md, "Security").
Commands that act on a run name it: the run this client started last, or
the one given to attach() or as run_id=.
"""

import collections
import itertools
import os
import pathlib
import socket
import threading
import time
from typing import Deque, Dict, Iterable, Iterator, List, Optional, Sequence, Union

from . import lcm as lcm_binding
from .auth import COMMAND_MAC_TAG, REPLY_MAC_TAG, key_for
from .channels import DEFAULT_PREFIX, Channels
from .errors import CommandTooLargeError, NoReplyError, ServiceError
from .frames import FrameAssembler, ParticleFrame
from .messages import (FINAL_STATES, Command, DiagnosticsRow, Frame, LogLine, PublishOptions, Reply, Scene,
                       Status, error_name, service_pb2, state_name)

SceneSource = Union[str, os.PathLike, Scene]

# The service's default --max-command-bytes; a ping reply says the real one.
DEFAULT_MAX_COMMAND_BYTES = 256 << 10
# Re-sends of a command come at retry_interval, doubling up to this.
MAX_RETRY_INTERVAL = 2.0


def make_publish_options(options=None, **kwargs) -> Optional[PublishOptions]:
    """PublishOptions from a message, a dict, or keyword arguments
    (every_steps, every_sim_seconds, fields, precision='FLOAT64', ...)."""
    if options is None and not kwargs:
        return None
    if isinstance(options, PublishOptions):
        message = PublishOptions()
        message.CopyFrom(options)
    else:
        message = PublishOptions()
        for key, value in {**(options or {}), **kwargs}.items():
            if value is None:
                continue
            if key == "fields":
                message.fields.extend(value.split(",") if isinstance(value, str) else value)
            elif key == "precision" and isinstance(value, str):
                message.precision = service_pb2.Precision.Value(value.upper())
            else:
                setattr(message, key, value)
    return message


def _vector(target, values: Sequence[float]) -> None:
    values = list(values)
    if not 1 <= len(values) <= 3:
        raise ValueError(f"a vector has 1 to 3 components, got {values}")
    for name, value in zip(("x", "y", "z"), values):
        setattr(target, name, float(value))


class Client:
    def __init__(self, lcm_url: Optional[str] = None, prefix: str = DEFAULT_PREFIX, *,
                 client_id: Optional[str] = None, timeout: float = 10.0, retry_interval: float = 0.5,
                 frames: bool = True, frame_queue: int = 256, frame_queue_bytes: int = 512 << 20,
                 diag_queue: int = 100000,
                 log_handler=None, key_file: Optional[str] = None, auth: Optional[bool] = None,
                 max_command_bytes: int = DEFAULT_MAX_COMMAND_BYTES):
        url = lcm_url if lcm_url is not None else lcm_binding.default_url()
        self.url = lcm_binding.with_receive_buffer(url)
        self.channels = Channels.for_prefix(prefix)
        self.client_id = (client_id or f"{socket.gethostname()}:{os.getpid()}:{id(self):x}")[:128]
        self.timeout = timeout
        self.retry_interval = retry_interval
        self.max_command_bytes = max_command_bytes
        self.run_id: Optional[str] = None  # the run that commands act on unless told otherwise
        self.frames_dropped = 0  # complete frames not taken from the queue in time
        self.replies_rejected = 0  # replies whose MAC did not check
        self._key = key_for(self.url, key_file, auth)
        self._lcm = lcm_binding.Lcm(self.url)
        self._ids = itertools.count(int(time.time() * 1000) % 1_000_000_000 * 1000 + 1)
        self._cv = threading.Condition()
        self._replies: "collections.OrderedDict[int, Reply]" = collections.OrderedDict()
        self._rejected_for_me = 0
        self._last_rejection = ""
        self._status: Optional[Status] = None
        self._status_count = 0
        self._frames: Deque[ParticleFrame] = collections.deque(maxlen=frame_queue)
        self._frame_bytes = 0
        self.frame_queue_bytes = frame_queue_bytes
        self._diag: Deque[DiagnosticsRow] = collections.deque(maxlen=diag_queue)
        self._logs: Deque[LogLine] = collections.deque(maxlen=10000)
        self._log_handler = log_handler
        self._assembler = FrameAssembler()
        self._closed = False
        self._lcm.subscribe(self.channels.reply, self._on_reply, queue_capacity=1000)
        self._lcm.subscribe(self.channels.status, self._on_status, queue_capacity=100)
        self._lcm.subscribe(self.channels.diag, self._on_diag, queue_capacity=1000)
        self._lcm.subscribe(self.channels.log, self._on_log, queue_capacity=1000)
        if frames:
            self._lcm.subscribe(self.channels.frame, self._on_frame, queue_capacity=2000)
        self._receiver = threading.Thread(target=self._receive, name="smps-client-receive", daemon=True)
        self._receiver.start()

    # ------------------------------------------------------------- receiving

    def _receive(self) -> None:
        while not self._closed:
            try:
                self._lcm.handle_timeout(0.1)
            except lcm_binding.LcmError:
                if self._closed:
                    return
                time.sleep(0.05)

    def _on_reply(self, channel: str, data: bytes, _utime: int) -> None:
        reply = Reply()
        reply.ParseFromString(data)
        if reply.client_id != self.client_id:
            return
        with self._cv:
            if self._key is not None:
                verdict = self._key.check(channel, data, REPLY_MAC_TAG)
                if verdict != "ok":
                    self.replies_rejected += 1
                    self._rejected_for_me += 1
                    self._last_rejection = verdict
                    return
            self._replies[reply.request_id] = reply
            while len(self._replies) > 1000:  # replies nobody waits for any more
                self._replies.popitem(last=False)
            self._cv.notify_all()

    def _on_status(self, _channel: str, data: bytes, _utime: int) -> None:
        status = Status()
        status.ParseFromString(data)
        with self._cv:
            self._status = status
            self._status_count += 1
            self._cv.notify_all()

    def _on_frame(self, _channel: str, data: bytes, _utime: int) -> None:
        message = Frame()
        message.ParseFromString(data)
        frame = self._assembler.add(message, len(data))
        if frame is None:
            return
        size = sum(a.nbytes for a in frame.fields.values())
        with self._cv:
            # Bounded in count and in bytes: the oldest frame not taken goes.
            while self._frames and (len(self._frames) == self._frames.maxlen
                                    or self._frame_bytes + size > self.frame_queue_bytes):
                old = self._frames.popleft()
                self._frame_bytes -= sum(a.nbytes for a in old.fields.values())
                self.frames_dropped += 1
            self._frames.append(frame)
            self._frame_bytes += size
            self._cv.notify_all()

    def _on_diag(self, _channel: str, data: bytes, _utime: int) -> None:
        row = DiagnosticsRow()
        row.ParseFromString(data)
        with self._cv:
            self._diag.append(row)
            self._cv.notify_all()

    def _on_log(self, _channel: str, data: bytes, _utime: int) -> None:
        line = LogLine()
        line.ParseFromString(data)
        if len(line.message) > 4096:  # kept lines are bounded in bytes too
            line.message = line.message[:4096] + " ..."
        with self._cv:
            self._logs.append(line)
        if self._log_handler is not None:
            self._log_handler(line)

    @property
    def frames_lost(self) -> int:
        """Frames dropped because a chunk of theirs never arrived."""
        return self._assembler.lost

    # -------------------------------------------------------------- commands

    def _encode(self, command: Command) -> bytes:
        """The bytes of one sending: stamped with the time now and, on an
        authenticated bus, signed."""
        command.sent_us = time.time_ns() // 1000
        data = command.SerializeToString()
        if self._key is not None:
            data = self._key.sign(self.channels.command, data, COMMAND_MAC_TAG)
        if len(data) > self.max_command_bytes:
            action = command.WhichOneof("action") or "command"
            raise CommandTooLargeError(
                f"the {action} command is {len(data)} bytes; the service takes at most {self.max_command_bytes} "
                f"(--max-command-bytes); a larger one would be refused (TOO_LARGE) or lost on the way")
        return data

    def request(self, command: Command, timeout: Optional[float] = None, check: bool = True) -> Reply:
        """Sends a command (filling request and client ids) and waits for its
        reply, re-sending it (same id, fresh time and MAC) while none comes."""
        timeout = self.timeout if timeout is None else timeout
        if not command.request_id:
            command.request_id = next(self._ids)
        command.client_id = self.client_id
        data = self._encode(command)
        deadline = time.monotonic() + timeout
        interval = self.retry_interval
        with self._cv:
            rejected_before = self._rejected_for_me
            while True:
                self._lcm.publish(self.channels.command, data)
                resend_at = min(deadline, time.monotonic() + interval)
                interval = min(MAX_RETRY_INTERVAL, interval * 2)
                while command.request_id not in self._replies:
                    left = resend_at - time.monotonic()
                    if left <= 0:
                        break
                    self._cv.wait(left)
                reply = self._replies.pop(command.request_id, None)
                if reply is not None:
                    break
                if time.monotonic() >= deadline:
                    action = command.WhichOneof("action") or "command"
                    if self._rejected_for_me > rejected_before and self._last_rejection == "missing":
                        raise NoReplyError(
                            f"no reply to {action} on {self.channels.command} within {timeout:g} s that this "
                            f"client could verify: the replies came unsigned (a service run with --no-auth: "
                            f"use auth=False, smps-ctl --no-auth)")
                    if self._rejected_for_me > rejected_before:
                        raise NoReplyError(
                            f"no reply to {action} on {self.channels.command} within {timeout:g} s that this "
                            f"client could verify: replies came with a MAC made with another key than "
                            f"{self._key.path or 'this client'}'s (give the client the service's key file)")
                    raise NoReplyError(f"no reply to {action} on {self.channels.command} within {timeout:g} s "
                                       f"(is smps-service running at {self.url}?)")
                data = self._encode(command)
        if check and reply.code != service_pb2.OK:
            raise ServiceError(error_name(reply.code), reply.message, reply.field, reply)
        return reply

    def _for_run(self, command: Command, run_id: Optional[str]) -> Command:
        run_id = run_id or self.run_id
        if not run_id:
            action = command.WhichOneof("action") or "command"
            raise ValueError(f"{action} names the run it acts on: start a run with this client, or call "
                             f"attach() (the service's current run) or pass run_id=")
        command.run_id = run_id
        return command

    def attach(self, run_id: Optional[str] = None, timeout: Optional[float] = None) -> str:
        """Makes `run_id` (default: the run the service's status shows now) the
        run this client's commands act on, and returns it."""
        if run_id is None:
            status = self.status(timeout=timeout)
            if not status.run_id:
                raise ServiceError("NO_RUN", "the service has no run to attach to")
            run_id = status.run_id
        self.run_id = run_id
        return run_id

    def ping(self, timeout: Optional[float] = None) -> Reply:
        command = Command()
        command.ping.SetInParent()
        reply = self.request(command, timeout)
        if reply.HasField("limits") and reply.limits.max_command_bytes:
            self.max_command_bytes = reply.limits.max_command_bytes
        return reply

    def start(self, scene: SceneSource, overrides: Iterable[str] = (), *, lockstep: bool = False,
              replace: bool = False, publish=None, record_dir: Optional[str] = None,
              path_on_service: bool = False, timeout: Optional[float] = None) -> Reply:
        """Starts a run and makes it the one this client's commands act on.
        `scene`: a Scene message, or a protobuf text file whose contents are
        sent (or, with path_on_service, its path, which the service reads
        below its --scene-root folders). `record_dir`: a folder below one of
        the service's --record-root folders (relative: below the first).
        `publish`: PublishOptions or a dict."""
        command = Command()
        start = command.start
        if isinstance(scene, Scene):
            start.scene.CopyFrom(scene)
        elif path_on_service:
            start.scene_path = os.fspath(scene)
        else:
            path = pathlib.Path(scene)
            start.scene_text = path.read_text()
            start.scene_name = os.fspath(scene)
        start.overrides.extend(overrides)
        return self._begin_run(command, start, lockstep, replace, publish, record_dir, timeout)

    def pause(self, timeout: Optional[float] = None, run_id: Optional[str] = None) -> Reply:
        command = Command()
        command.pause.SetInParent()
        return self.request(self._for_run(command, run_id), timeout)

    def resume(self, timeout: Optional[float] = None, run_id: Optional[str] = None) -> Reply:
        command = Command()
        command.resume.SetInParent()
        return self.request(self._for_run(command, run_id), timeout)

    def stop(self, reason: Optional[str] = None, timeout: Optional[float] = None,
             run_id: Optional[str] = None) -> Reply:
        command = Command()
        command.stop.SetInParent()
        if reason:
            command.stop.reason = reason
        return self.request(self._for_run(command, run_id), timeout)

    def cancel(self, timeout: Optional[float] = None, run_id: Optional[str] = None) -> Reply:
        """Ends the step in progress; its own reply comes CANCELLED."""
        command = Command()
        command.cancel.SetInParent()
        return self.request(self._for_run(command, run_id), timeout)

    def set(self, *, gravity: Optional[Sequence[float]] = None, viscosity: Optional[float] = None,
            courant: Optional[float] = None, max_dt: Optional[float] = None, overrides: Iterable[str] = (),
            publish=None, timeout: Optional[float] = None, run_id: Optional[str] = None) -> Reply:
        """Changes parameters of the run at the next step boundary, all or none."""
        command = Command()
        parameters = command.set
        parameters.SetInParent()
        if gravity is not None:
            _vector(parameters.gravity, gravity)
        if viscosity is not None:
            parameters.kinematic_viscosity = viscosity
        if courant is not None:
            parameters.courant = courant
        if max_dt is not None:
            parameters.max_dt = max_dt
        parameters.overrides.extend(overrides)
        options = make_publish_options(publish)
        if options is not None:
            parameters.publish.CopyFrom(options)
        return self.request(self._for_run(command, run_id), timeout)

    def step(self, steps: Optional[int] = None, until_time: Optional[float] = None,
             timeout: Optional[float] = None, run_id: Optional[str] = None) -> "service_pb2.StepResult":
        """Lockstep: advances (one step by default) and returns the new time,
        step and the force on each wall group, once the target is reached.
        The service serves other commands meanwhile; a step that ends early
        raises ServiceError (CANCELLED, RUN_FAILED). `timeout` must cover
        the step's wall time."""
        command = Command()
        command.step.SetInParent()
        if steps is not None:
            command.step.steps = steps
        if until_time is not None:
            command.step.until_time = until_time
        return self.request(self._for_run(command, run_id), timeout).result

    def set_wall_motion(self, group: str, velocity: Sequence[float], timeout: Optional[float] = None,
                        run_id: Optional[str] = None) -> Reply:
        command = Command()
        command.set_wall_motion.group = group
        _vector(command.set_wall_motion.velocity, velocity)
        return self.request(self._for_run(command, run_id), timeout)

    def snapshot(self, fields: Iterable[str] = (), precision: str = "FLOAT64",
                 timeout: Optional[float] = None, run_id: Optional[str] = None) -> Reply:
        command = Command()
        command.snapshot.SetInParent()
        command.snapshot.fields.extend(fields)
        command.snapshot.precision = service_pb2.Precision.Value(precision.upper())
        return self.request(self._for_run(command, run_id), timeout)

    def save_checkpoint(self, dir: Optional[str] = None, timeout: Optional[float] = None,
                        run_id: Optional[str] = None) -> "service_pb2.CheckpointInfo":
        """Writes the run's checkpoint, `dir`/checkpoint.smps below the
        service's --record-root (default: the run's record_dir), at the step
        boundary where the service takes the command. Returns what was
        written (path, step, time, bytes)."""
        command = Command()
        command.save_checkpoint.SetInParent()
        if dir is not None:
            command.save_checkpoint.dir = os.fspath(dir)
        return self.request(self._for_run(command, run_id), timeout).checkpoint

    def restore_checkpoint(self, dir: str, *, lockstep: bool = False, replace: bool = False, publish=None,
                           record_dir: Optional[str] = None, timeout: Optional[float] = None) -> Reply:
        """Starts a run from `dir`/checkpoint.smps (below the service's
        --record-root): it continues, bit for bit, the run the checkpoint
        was written of, as a new run that this client's commands then act
        on. `record_dir` continues that run's recording there."""
        command = Command()
        restore = command.restore_checkpoint
        restore.dir = os.fspath(dir)
        return self._begin_run(command, restore, lockstep, replace, publish, record_dir, timeout)

    def _begin_run(self, command, action, lockstep, replace, publish, record_dir, timeout) -> Reply:
        """What a start and a restore share: the run's options, and this client taking the new run."""
        action.lockstep = lockstep
        action.replace = replace
        options = make_publish_options(publish)
        if options is not None:
            action.publish.CopyFrom(options)
        if record_dir is not None:
            action.record_dir = os.fspath(record_dir)
        reply = self.request(command, timeout)
        self.run_id = reply.run_id
        return reply

    # ----------------------------------------------------------------- state

    def status(self, timeout: Optional[float] = None, fresh: bool = True) -> Status:
        """The service's latest heartbeat (a new one unless fresh=False)."""
        timeout = self.timeout if timeout is None else timeout
        deadline = time.monotonic() + timeout
        with self._cv:
            seen = self._status_count if fresh else 0
            while self._status is None or self._status_count <= seen and fresh:
                left = deadline - time.monotonic()
                if left <= 0:
                    raise NoReplyError(f"no status on {self.channels.status} within {timeout:g} s "
                                       f"(is smps-service running at {self.url}?)")
                self._cv.wait(left)
            return self._status

    def wait_for_state(self, states: Union[str, Iterable[str]], timeout: Optional[float] = None,
                       run_id: Optional[str] = None) -> Status:
        """Waits until the status shows one of `states` (names such as
        'FINISHED'), for `run_id` if given. A final state other than those
        asked for raises ServiceError with the run's reason."""
        wanted = {states} if isinstance(states, str) else set(states)
        timeout = self.timeout if timeout is None else timeout
        deadline = time.monotonic() + timeout
        with self._cv:
            while True:
                status = self._status
                if status is not None and (run_id is None or status.run_id == run_id):
                    name = state_name(status.state)
                    if name in wanted:
                        return status
                    if name in FINAL_STATES and status.run_id and run_id is not None:
                        raise ServiceError(name, status.reason or name.lower())
                left = deadline - time.monotonic()
                if left <= 0:
                    seen = state_name(status.state) if status is not None else "no status"
                    raise NoReplyError(f"state {sorted(wanted)} not reached within {timeout:g} s (last: {seen})")
                self._cv.wait(min(left, 0.5))

    def wait_until_finished(self, run_id: str, timeout: Optional[float] = None) -> Status:
        """Waits for the run's end; FAILED or STOPPED raise ServiceError."""
        return self.wait_for_state("FINISHED", timeout, run_id)

    def frames(self, timeout: Optional[float] = None, run_id: Optional[str] = None,
               until_finished: bool = True) -> Iterator[ParticleFrame]:
        """Yields complete frames as they arrive. Ends after `timeout` seconds
        without a frame, or once the run is over and its frames are drained."""
        timeout = self.timeout if timeout is None else timeout
        while True:
            with self._cv:
                deadline = time.monotonic() + timeout
                while not self._frames:
                    if until_finished and self._run_over(run_id) and not self._frames:
                        # The last frame may still be on its way.
                        self._cv.wait(0.3)
                        if not self._frames:
                            return
                        break
                    left = deadline - time.monotonic()
                    if left <= 0:
                        return
                    self._cv.wait(min(left, 0.25))
                frame = self._frames.popleft()
                self._frame_bytes -= sum(a.nbytes for a in frame.fields.values())
            if run_id is None or frame.run_id == run_id:
                yield frame

    def _run_over(self, run_id: Optional[str]) -> bool:
        status = self._status
        if status is None or (run_id is not None and status.run_id != run_id):
            return False
        return state_name(status.state) in FINAL_STATES

    def take_frames(self) -> List[ParticleFrame]:
        with self._cv:
            frames = list(self._frames)
            self._frames.clear()
            self._frame_bytes = 0
            return frames

    def take_diagnostics(self, run_id: Optional[str] = None) -> List[DiagnosticsRow]:
        with self._cv:
            rows = list(self._diag)
            self._diag.clear()
        return [r for r in rows if run_id is None or r.run_id == run_id]

    def take_logs(self) -> List[LogLine]:
        with self._cv:
            lines = list(self._logs)
            self._logs.clear()
            return lines

    # ----------------------------------------------------------------- close

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        self._receiver.join(timeout=2)
        self._lcm.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
