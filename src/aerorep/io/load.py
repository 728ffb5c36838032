"""One entry point for every vehicle description: a vehicle file, a ``stages:`` file, or an
OpenRocket design."""

from __future__ import annotations

from pathlib import Path


def load(path: str | Path, *, motor_dirs=()):
    """The :class:`~aerorep.vehicle.model.Vehicle` of a single-stage vehicle file or ``.ork``
    design, or the :class:`~aerorep.vehicle.stack.Stack` of a ``stages:`` file.

    For an ``.ork`` whose motor file is not found in ``motor_dirs`` (or beside the design),
    the thrust curve OpenRocket stored in its simulation is used (see
    :func:`aerorep.io.ork_motor.eng_from_stored`).
    """
    from aerorep.io.stages_yaml import is_multistage, load_stack
    from aerorep.io.vehicle_yaml import load_vehicle

    path = Path(path)
    if path.suffix.lower() == ".ork":
        from aerorep.cli import _load  # the importer path with the stored-thrust fallback

        return _load(path, motor_dirs)
    if is_multistage(path):
        return load_stack(path)
    from aerorep.errors import MultistageFileError

    try:
        return load_vehicle(path)
    except MultistageFileError:  # a stages: key the line test missed (flow style, quoted)
        return load_stack(path)
