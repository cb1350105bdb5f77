"""The xArm6 itself: its MuJoCo model built from UFACTORY's URDF and meshes
(:mod:`~legible_il.arm.xarm6`) and its speed limits (:mod:`~legible_il.arm.limits`), the one
definition whatever moves the arm obeys. The ground floor under ``task`` (whose scene holds
the arm) and ``robots`` (the simulated and the real arm behind LeRobot's ``Robot``)."""
