"""Python client of smps-service: an LCM binding (ctypes on liblcm.so.1), the
client API, the reader of recorded .lcm logs and the smps-ctl command line.

The protobuf modules (smps.v1.scene_pb2, smps.v1.service_pb2) are generated
by the build into <build>/python/smps/v1; this package extends its path over
every `smps` folder on sys.path so that both halves import as one package.
"""

from pkgutil import extend_path

__path__ = extend_path(__path__, __name__)

from .errors import NoReplyError, ServiceError, SmpsError  # noqa: E402
from .lcm import EventLog, Lcm, default_url  # noqa: E402

__all__ = [
    "Client",
    "EventLog",
    "Lcm",
    "NoReplyError",
    "ServiceError",
    "SmpsError",
    "default_url",
    "read_log",
]


def __getattr__(name):
    # The client and the log reader need the generated protobuf modules;
    # importing them lazily keeps `smps.lcm` usable without a build.
    if name == "Client":
        from .client import Client

        return Client
    if name == "read_log":
        from .recording import read_log

        return read_log
    raise AttributeError(name)
