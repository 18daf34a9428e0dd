"""A ctypes binding of Debian's liblcm.so.1 (there is no Python LCM package).

Covers what the client needs: publish, subscribe with a Python callback,
handle with a timeout, the file descriptor for select(), and LCM's event-log
reader and writer for the .lcm files that lcm-logger records. Payloads are
raw bytes; on the smps channels they are serialized protobuf messages.
"""

import ctypes
import ctypes.util
import os
import select
import threading
import time
from typing import Callable, Iterator, NamedTuple, Optional

DEFAULT_URL = "udpm://239.255.76.67:7667?ttl=0"
# Frames arrive in bursts of ~60 KB chunks; the kernel's default receive
# buffer (~208 KB) overflows after a few of them while Python decodes.
DEFAULT_RECV_BUF_SIZE = 2 * 1024 * 1024


def default_url() -> str:
    """LCM_DEFAULT_URL if set, else a multicast address that stays on the host."""
    return os.environ.get("LCM_DEFAULT_URL") or DEFAULT_URL


def with_receive_buffer(url: str, size: int = DEFAULT_RECV_BUF_SIZE) -> str:
    """Adds recv_buf_size to a udpm URL that does not set it."""
    if not url.startswith("udpm://") or "recv_buf_size=" in url:
        return url
    return url + ("&" if "?" in url else "?") + f"recv_buf_size={size}"



class _Closing:
    """Context manager and finaliser for wrappers of a C handle: close()."""

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __del__(self):
        try:
            self.close()
        except Exception:  # noqa: BLE001 - interpreter shutdown
            pass

class _RecvBuf(ctypes.Structure):
    _fields_ = [
        ("data", ctypes.c_void_p),
        ("data_size", ctypes.c_uint32),
        ("recv_utime", ctypes.c_int64),
        ("lcm", ctypes.c_void_p),
    ]


class _EventLogEvent(ctypes.Structure):
    _fields_ = [
        ("eventnum", ctypes.c_int64),
        ("timestamp", ctypes.c_int64),
        ("channellen", ctypes.c_int32),
        ("datalen", ctypes.c_int32),
        ("channel", ctypes.c_void_p),
        ("data", ctypes.c_void_p),
    ]


_Handler = ctypes.CFUNCTYPE(None, ctypes.POINTER(_RecvBuf), ctypes.c_char_p, ctypes.c_void_p)


def _load_library() -> ctypes.CDLL:
    name = os.environ.get("SMPS_LIBLCM") or "liblcm.so.1"
    try:
        lib = ctypes.CDLL(name)
    except OSError:
        found = ctypes.util.find_library("lcm")
        if not found:
            raise OSError(f"cannot load {name}: install Debian's liblcm1 (scripts/setup)") from None
        lib = ctypes.CDLL(found)
    vp, cp, ci = ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int
    signatures = {
        "lcm_create": (vp, [cp]),
        "lcm_destroy": (None, [vp]),
        "lcm_publish": (ci, [vp, cp, vp, ctypes.c_uint]),
        "lcm_subscribe": (vp, [vp, cp, _Handler, vp]),
        "lcm_unsubscribe": (ci, [vp, vp]),
        "lcm_subscription_set_queue_capacity": (ci, [vp, ci]),
        "lcm_handle": (ci, [vp]),
        "lcm_handle_timeout": (ci, [vp, ci]),
        "lcm_get_fileno": (ci, [vp]),
        "lcm_eventlog_create": (vp, [cp, cp]),
        "lcm_eventlog_read_next_event": (ctypes.POINTER(_EventLogEvent), [vp]),
        "lcm_eventlog_free_event": (None, [ctypes.POINTER(_EventLogEvent)]),
        "lcm_eventlog_write_event": (ci, [vp, ctypes.POINTER(_EventLogEvent)]),
        "lcm_eventlog_destroy": (None, [vp]),
    }
    for function, (restype, argtypes) in signatures.items():
        f = getattr(lib, function)
        f.restype = restype
        f.argtypes = argtypes
    return lib


_lib = None
_lib_lock = threading.Lock()


def library() -> ctypes.CDLL:
    global _lib
    with _lib_lock:
        if _lib is None:
            _lib = _load_library()
        return _lib


class LcmError(RuntimeError):
    pass


MessageHandler = Callable[[str, bytes, int], None]


class Subscription:
    """A live subscription; keeps its C callback alive until unsubscribed."""

    def __init__(self, lcm: "Lcm", channel: str, handler: MessageHandler):
        self.channel = channel
        self._handler = handler
        self._callback = _Handler(self._dispatch)
        self._lcm = lcm
        self._ptr = library().lcm_subscribe(lcm._ptr, channel.encode(), self._callback, None)
        if not self._ptr:
            raise LcmError(f"lcm_subscribe failed for channel {channel!r}")

    def set_queue_capacity(self, messages: int) -> None:
        library().lcm_subscription_set_queue_capacity(self._ptr, messages)

    def _dispatch(self, rbuf, channel, _user):
        # An exception must not cross the C boundary (ctypes would only print it).
        try:
            buf = rbuf.contents
            data = ctypes.string_at(buf.data, buf.data_size) if buf.data_size else b""
            self._handler(channel.decode(errors="replace"), data, buf.recv_utime)
        except Exception as error:  # noqa: BLE001 - reported, never raised into C
            self._lcm._handler_errors.append(error)


class Lcm(_Closing):
    """One LCM instance (lcm_t). Publishing is safe from any thread; handle()
    must be called from one thread at a time."""

    def __init__(self, url: Optional[str] = None):
        self.url = url if url is not None else default_url()
        self._ptr = library().lcm_create(self.url.encode())
        if not self._ptr:
            raise LcmError(f"cannot open LCM at {self.url!r}")
        self._subscriptions = []
        self._handler_errors = []
        self._lock = threading.Lock()

    def publish(self, channel: str, data: bytes) -> None:
        if self._ptr is None:
            raise LcmError("LCM instance is closed")
        status = library().lcm_publish(self._ptr, channel.encode(), data, len(data))
        if status != 0:
            raise LcmError(f"lcm_publish failed on {channel!r} ({len(data)} bytes)")

    def subscribe(self, channel: str, handler: MessageHandler, queue_capacity: int = 0) -> Subscription:
        """channel is an LCM channel regex; handler(channel, data, recv_utime)."""
        with self._lock:
            subscription = Subscription(self, channel, handler)
            if queue_capacity > 0:
                subscription.set_queue_capacity(queue_capacity)
            self._subscriptions.append(subscription)
            return subscription

    def unsubscribe(self, subscription: Subscription) -> None:
        with self._lock:
            if subscription in self._subscriptions and self._ptr is not None:
                library().lcm_unsubscribe(self._ptr, subscription._ptr)
                self._subscriptions.remove(subscription)

    def fileno(self) -> int:
        return library().lcm_get_fileno(self._ptr)

    def handle_timeout(self, timeout_s: float) -> bool:
        """Dispatches at most one message; False when none came in time."""
        status = library().lcm_handle_timeout(self._ptr, max(0, int(timeout_s * 1000)))
        if status < 0:
            raise LcmError("lcm_handle_timeout failed")
        return status > 0

    def handle_for(self, seconds: float) -> None:
        """Dispatches every message that arrives during `seconds`."""
        deadline = time.monotonic() + seconds
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                return
            self.handle_timeout(left)

    def wait_readable(self, timeout_s: float) -> bool:
        readable, _, _ = select.select([self.fileno()], [], [], timeout_s)
        return bool(readable)

    def take_handler_errors(self) -> list:
        errors, self._handler_errors = self._handler_errors, []
        return errors

    def close(self) -> None:
        with self._lock:
            if self._ptr is not None:
                library().lcm_destroy(self._ptr)
                self._ptr = None
                self._subscriptions.clear()



class LogEvent(NamedTuple):
    eventnum: int
    timestamp: int  # microseconds since the epoch, when it was received
    channel: str
    data: bytes


class EventLog(_Closing):
    """LCM's event-log file (.lcm), as written by lcm-logger: read or write."""

    def __init__(self, path: str, mode: str = "r"):
        if mode not in ("r", "w", "a"):
            raise ValueError("mode must be 'r', 'w' or 'a'")
        if mode == "r" and not os.path.isfile(path):
            raise FileNotFoundError(path)
        self.path = path
        self._ptr = library().lcm_eventlog_create(os.fsencode(path), mode.encode())
        if not self._ptr:
            raise LcmError(f"cannot open event log {path!r} (mode {mode!r})")

    def __iter__(self) -> Iterator[LogEvent]:
        lib = library()
        while self._ptr is not None:
            event = lib.lcm_eventlog_read_next_event(self._ptr)
            if not event:
                return
            try:
                e = event.contents
                channel = ctypes.string_at(e.channel, e.channellen).decode(errors="replace")
                data = ctypes.string_at(e.data, e.datalen) if e.datalen > 0 else b""
                item = LogEvent(e.eventnum, e.timestamp, channel, data)
            finally:
                lib.lcm_eventlog_free_event(event)
            yield item

    def write(self, channel: str, data: bytes, timestamp_us: Optional[int] = None) -> None:
        channel_bytes = channel.encode()
        channel_buf = ctypes.create_string_buffer(channel_bytes)
        data_buf = ctypes.create_string_buffer(data, len(data))
        event = _EventLogEvent(
            0,
            timestamp_us if timestamp_us is not None else int(time.time() * 1e6),
            len(channel_bytes),
            len(data),
            ctypes.cast(channel_buf, ctypes.c_void_p),
            ctypes.cast(data_buf, ctypes.c_void_p),
        )
        if library().lcm_eventlog_write_event(self._ptr, ctypes.byref(event)) != 0:
            raise LcmError(f"cannot write to event log {self.path!r}")

    def close(self) -> None:
        if self._ptr is not None:
            library().lcm_eventlog_destroy(self._ptr)
            self._ptr = None

