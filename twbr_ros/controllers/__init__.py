"""Control laws (no rclpy), chosen by name through :data:`REGISTRY`."""

from twbr_ros.controllers.base import REGISTRY, Controller, ControllerError, Reference, make_controller

__all__ = ["REGISTRY", "Controller", "ControllerError", "Reference", "make_controller"]
