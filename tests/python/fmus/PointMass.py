from pythonfmu import Fmi2Causality, Fmi2Initial, Fmi2Slave, Fmi2Variability, Real


class PointMass(Fmi2Slave):
    """A 3-DoF point mass: m dv/dt = m g e_z + F, dr/dt = v, with z downwards (gravity along
    +z). Over a step the force input holds, so each step is exact for that force:
    v += a h, r += v h + a h^2 / 2 with a = g e_z + F/m.

    The outputs are initial="exact" (their start values are the initial values): pythonfmu
    writes no ModelStructure/InitialUnknowns, which calculated outputs would need."""

    author = "parachute tests"
    description = "3-DoF point mass under gravity (+z) and an applied force F"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.m, self.g = 100.0, 9.81
        self.F_x = self.F_y = self.F_z = 0.0
        self.v_x, self.v_y, self.v_z = 0.0, 0.0, 100.0
        self.x = self.y = self.z = 0.0
        for n in ("F_x", "F_y", "F_z"):
            self.register_variable(Real(n, causality=Fmi2Causality.input))
        for n in ("m", "g"):
            self.register_variable(Real(n, causality=Fmi2Causality.parameter,
                                        variability=Fmi2Variability.tunable))
        for n in ("v_x", "v_y", "v_z", "x", "y", "z"):
            # the outputs' start values are the initial state (settable before initialization)
            self.register_variable(Real(n, causality=Fmi2Causality.output,
                                        variability=Fmi2Variability.continuous,
                                        initial=Fmi2Initial.exact))

    def do_step(self, current_time, step_size):
        h = step_size
        a = (self.F_x / self.m, self.F_y / self.m, self.g + self.F_z / self.m)
        v = (self.v_x, self.v_y, self.v_z)
        self.x, self.y, self.z = (r + vi * h + 0.5 * ai * h * h
                                  for r, vi, ai in zip((self.x, self.y, self.z), v, a))
        self.v_x, self.v_y, self.v_z = (vi + ai * h for vi, ai in zip(v, a))
        return True
