import pytest

from heavylift.dbc.machine import load_machine


@pytest.fixture(scope="session")
def machine():
    return load_machine()


@pytest.fixture(scope="session")
def heavy_path(machine):
    return str(machine.payload("heavy").model)


@pytest.fixture(scope="session")
def light_path(machine):
    return str(machine.payload("light").model)


@pytest.fixture(scope="session")
def rigid_model(machine):
    """The heavy payload's rigid model, as the controller builds it."""
    from heavylift.control.rigid_model import RigidModel

    return RigidModel(machine.payload("heavy").model, machine.model_joints, machine.model.payload_site,
                      machine.model.flex_prefix)
