"""The simulated cases by name, without importing the simulation (the CLI lists them)."""

FRICTION_CASES = {  # --friction: (plant friction form, controller compensation)
    "none": ("none", "none"),
    "uncompensated": ("paper", "none"),
    "compensated": ("paper", "compensated"),
}
TASK_NAMES = ("heavy", "light")  # virtual_bus.plant.tasks.TASKS; a test keeps the two in step
