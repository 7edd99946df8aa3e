from pythonfmu import Fmi2Causality, Fmi2Initial, Fmi2Slave, Fmi2Variability, Integer, Real


class LoadCell(Fmi2Slave):
    """A payload load cell and drag-over-weight monitor: reads the riser force F [N].

    The outputs are initial="exact" (their start values are the initial values): pythonfmu
    writes no ModelStructure/InitialUnknowns, which outputs with the default initial
    ("calculated") would need, and fmpy's validation would refuse the FMU."""

    author = "parachute tests"
    description = "Payload load cell: drag over weight n = F/(m*g), peak force, step counter"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.F = 0.0
        self.m = 100.0
        self.g = 9.81
        self.F_seen = 0.0
        self.n_load = 0.0
        self.F_peak = 0.0
        self.t_seen = 0.0
        self.steps = 0
        self.register_variable(Real("F", causality=Fmi2Causality.input))
        self.register_variable(Real("m", causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable))
        self.register_variable(Real("g", causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable))
        self.register_variable(Real("F_seen", causality=Fmi2Causality.output, initial=Fmi2Initial.exact))
        self.register_variable(Real("n_load", causality=Fmi2Causality.output, initial=Fmi2Initial.exact))
        self.register_variable(Real("F_peak", causality=Fmi2Causality.output, initial=Fmi2Initial.exact))
        self.register_variable(Real("t_seen", causality=Fmi2Causality.output, initial=Fmi2Initial.exact))
        self.register_variable(Integer("steps", causality=Fmi2Causality.output,
                                       variability=Fmi2Variability.discrete,
                                       initial=Fmi2Initial.exact))

    def do_step(self, current_time, step_size):
        self.F_seen = self.F
        self.t_seen = current_time
        self.n_load = self.F / (self.m * self.g)
        self.F_peak = max(self.F_peak, self.F)
        self.steps += 1
        return True
