"""The generated protobuf modules, with a clear error when the build has not
generated them (they live in <build>/python, which must be on PYTHONPATH)."""

try:
    from smps.v1 import scene_pb2, service_pb2
except ImportError as error:  # pragma: no cover - depends on the environment
    raise ImportError(
        "smps.v1.service_pb2 not found: build the project (cmake --build BUILD) and put "
        "BUILD/python on PYTHONPATH, or use the smps-ctl launcher in BUILD/bin"
    ) from error

Command = service_pb2.Command
Reply = service_pb2.Reply
Status = service_pb2.Status
Frame = service_pb2.Frame
DiagnosticsRow = service_pb2.DiagnosticsRow
LogLine = service_pb2.LogLine
PublishOptions = service_pb2.PublishOptions
Scene = scene_pb2.Scene

FINAL_STATES = ("FINISHED", "FAILED", "STOPPED")


def state_name(value: int) -> str:
    return service_pb2.State.Name(value)


def error_name(value: int) -> str:
    return service_pb2.ErrorCode.Name(value)
