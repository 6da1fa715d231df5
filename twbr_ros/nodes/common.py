"""Shared glue for the nodes: parameter schemas, diagnostics helpers and the entry-point runner."""

from __future__ import annotations

import sys
from dataclasses import dataclass
from typing import Any, Callable, Sequence

import yaml

from twbr_ros.netdefaults import apply_network_defaults
from twbr_ros.resources import config_path


class StartupError(RuntimeError):
    """A node cannot start (bad parameter, missing file); ``str()`` is the one line users see."""


@dataclass(frozen=True)
class Param:
    """One declared parameter: name, description with unit, and validation.

    The default value lives in ``config/<node>.yaml``, not here, so that file is the one place
    users read and copy defaults from.
    """

    name: str
    description: str
    range: tuple[float, float] | None = None
    choices: tuple[str, ...] | None = None
    read_only: bool = False


def load_defaults(node_key: str, filename: str) -> dict[str, Any]:
    """``ros__parameters`` of ``node_key`` in the package's ``config/<filename>``."""
    path = config_path(filename)
    data = yaml.safe_load(path.read_text()) or {}
    try:
        return dict(data[node_key]["ros__parameters"])
    except (KeyError, TypeError) as err:
        raise StartupError(f"{path}: expected '{node_key}: ros__parameters:'") from err


def _range_text(p: Param) -> str:
    if p.choices:
        return "one of " + ", ".join(p.choices)
    assert p.range is not None
    return f"in [{p.range[0]:g}, {p.range[1]:g}]"


def declare_schema(node: Any, schema: Sequence[Param], node_key: str, filename: str) -> dict[str, Any]:
    """Declare every parameter of ``schema`` on ``node`` with a ParameterDescriptor (type from the
    YAML default, range, description, read-only), and return the validated values.

    Raises :class:`StartupError` with one line naming the parameter and what it allows.
    """
    from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor
    from rclpy.exceptions import InvalidParameterTypeException, InvalidParameterValueException

    defaults = load_defaults(node_key, filename)
    names = {p.name for p in schema}
    extra = set(defaults) - names
    missing = names - set(defaults)
    if extra or missing:
        raise StartupError(f"config/{filename}: unknown {sorted(extra)} / missing {sorted(missing)} parameters")
    values: dict[str, Any] = {}
    for p in schema:
        default = defaults[p.name]
        desc = ParameterDescriptor(description=p.description, read_only=p.read_only)
        if p.range is not None and not p.choices:
            if isinstance(default, bool) or not isinstance(default, (int, float)):
                raise StartupError(f"config/{filename}: {p.name} must be a number")
            if isinstance(default, int):
                desc.integer_range = [IntegerRange(from_value=int(p.range[0]), to_value=int(p.range[1]), step=0)]
            else:
                desc.floating_point_range = [
                    FloatingPointRange(from_value=float(p.range[0]), to_value=float(p.range[1]), step=0.0)
                ]
        if p.choices:
            desc.additional_constraints = _range_text(p)
        try:
            value = node.declare_parameter(p.name, default, desc).value
        except InvalidParameterValueException as err:
            given = _override_value(node, p.name)
            raise StartupError(f"parameter {p.name}={given} is out of range: must be {_range_text(p)}") from err
        except InvalidParameterTypeException as err:
            raise StartupError(
                f"parameter {p.name} has the wrong type: expected {type(default).__name__} like {default!r}"
            ) from err
        if p.choices and value not in p.choices:
            raise StartupError(f"parameter {p.name}={value!r} is not allowed: must be {_range_text(p)}")
        if p.range is not None and not p.choices and not (p.range[0] <= value <= p.range[1]):
            raise StartupError(f"parameter {p.name}={value} is out of range: must be {_range_text(p)}")
        values[p.name] = value
    return values


def _override_value(node: Any, name: str) -> Any:
    try:
        ov = node._parameter_overrides.get(name)  # noqa: SLF001 - only for the error message
        return ov.value if ov is not None else "?"
    except Exception:  # noqa: BLE001
        return "?"


def schema_help(prog: str, summary: str, schema: Sequence[Param], node_key: str, filename: str) -> str:
    """The text ``--help`` prints: usage, and each parameter with default, range and meaning."""
    try:
        defaults = load_defaults(node_key, filename)
    except (StartupError, FileNotFoundError):
        defaults = {}
    lines = [
        f"usage: {prog} [--ros-args -p NAME:=VALUE ... -r FROM:=TO ... --params-file FILE]",
        "",
        summary,
        "",
        f"parameters (defaults from config/{filename}):",
    ]
    for p in schema:
        extra = f" {_range_text(p)}" if (p.range or p.choices) else ""
        ro = " (read-only)" if p.read_only else ""
        lines.append(f"  {p.name} = {defaults.get(p.name, '?')!r}{extra}{ro}")
        lines.append(f"      {p.description}")
    return "\n".join(lines)


EXECUTORS = ("events", "single")


def make_executor(kind: str, context: Any = None) -> Any:
    """``events``: rclpy's EventsExecutor (callbacks dispatched from middleware events, no wait-set
    rebuild per wake-up); ``single``: the SingleThreadedExecutor."""
    if kind == "events":
        from rclpy.experimental import EventsExecutor

        return EventsExecutor(context=context)
    if kind == "single":
        from rclpy.executors import SingleThreadedExecutor

        return SingleThreadedExecutor(context=context)
    raise StartupError(f"TWBR_EXECUTOR={kind!r} is not one of {', '.join(EXECUTORS)}")


def run_node(
    factory: Callable[[], Any],
    args: Sequence[str] | None,
    help_text: Callable[[], str],
    prog: str,
) -> int:
    """Entry-point body shared by every node: network defaults, ``rclpy.init(args=...)``, spin,
    clean shutdown on SIGINT/SIGTERM, and one-line errors at startup.

    The executor is chosen by the environment variable ``TWBR_EXECUTOR``: ``single`` (default) or
    ``events`` (experimental: in our lockstep graph rclpy's EventsExecutor was seen to spin at
    100 % CPU and ignore SIGTERM, so it is opt-in)."""
    import os

    argv = list(sys.argv if args is None else args)
    user = argv[1 : argv.index("--ros-args")] if "--ros-args" in argv else argv[1:]
    if "-h" in user or "--help" in user:
        print(help_text())
        return 0
    apply_network_defaults()
    import rclpy
    from rclpy.executors import ExternalShutdownException

    rclpy.init(args=argv)
    node = None
    try:
        try:
            ex = make_executor(os.environ.get("TWBR_EXECUTOR", "single"))
            node = factory()
        except StartupError as err:
            print(f"{prog}: {err}", file=sys.stderr)
            return 2
        ex.add_node(node)
        ex.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return getattr(node, "exit_code", 0) or 0


def hot_publisher(node: Any, msg_type: Any, topic: str, qos: Any) -> Any:
    """A publisher for a per-sample topic, without rclpy's default QoS-event handlers: each one is
    a waitable the executor re-adds to its wait set on every wake-up, which at 500 Hz lockstep
    costs more than the message itself."""
    from rclpy.event_handler import PublisherEventCallbacks

    return node.create_publisher(msg_type, topic, qos, event_callbacks=PublisherEventCallbacks(use_default_callbacks=False))


def hot_subscription(node: Any, msg_type: Any, topic: str, callback: Callable[[Any], None], qos: Any) -> Any:
    """A subscription for a per-sample topic, without default QoS-event handlers (see
    :func:`hot_publisher`)."""
    from rclpy.event_handler import SubscriptionEventCallbacks

    return node.create_subscription(msg_type, topic, callback, qos, event_callbacks=SubscriptionEventCallbacks(use_default_callbacks=False))


def diagnostics(node: Any, kind: str, level: Any, message: str, values: dict[str, Any], stamp: Any = None) -> Any:
    """A DiagnosticArray with one status ``<node name>: <kind>`` carrying ``values`` as strings."""
    from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue

    st = DiagnosticStatus(name=f"{node.get_name()}: {kind}", hardware_id="twbr", level=level, message=message)
    st.values = [KeyValue(key=k, value=str(v)) for k, v in values.items()]
    arr = DiagnosticArray(status=[st])
    arr.header.stamp = stamp if stamp is not None else node.get_clock().now().to_msg()
    return arr
