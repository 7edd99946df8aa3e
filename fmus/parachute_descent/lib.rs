//! The binary of ParachuteDescent.fmu and of its FMI 3.0 twin: the model's FMI 2.0 and FMI 3.0
//! functions under their C names.
parachute::export_fmi2!(parachute::parachute_descent::ParachuteDescentModel: CoSimulation, ModelExchange);
parachute::export_fmi3!(parachute::parachute_descent::ParachuteDescentModel: CoSimulation, ModelExchange);
