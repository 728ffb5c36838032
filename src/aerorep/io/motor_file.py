"""One reader for every motor file aerorep takes: RASP ``.eng`` or RockSim ``.rse``, by suffix."""

from __future__ import annotations

from pathlib import Path

from aerorep.vehicle.motor import Motor

#: Suffixes of the motor files aerorep reads (case ignored).
MOTOR_FILE_SUFFIXES = (".eng", ".rse")


def read_motor_file(path: str | Path, *, designation: str | None = None) -> Motor:
    """The motor of a RockSim ``.rse`` file (:func:`aerorep.io.rse.read_rse`) or, for any
    other suffix, of a RASP ``.eng`` file (:func:`aerorep.io.eng.read_eng`); SI units.

    The vehicle file's ``motor.thrust_curve`` and ``motor.motor_folder`` and the ``aerorep
    motor`` command all read through here, so one file is read the same way everywhere.
    """
    if Path(path).suffix.lower() == ".rse":
        from aerorep.io.rse import read_rse

        return read_rse(path, designation=designation)
    from aerorep.io.eng import read_eng

    return read_eng(path, designation=designation)
