//! ParachuteForce.fmu's binary: the force element's 44 FMI 2.0 functions under their C names.
parachute::export_fmi2!(parachute::force_model::ParachuteForceModel: CoSimulation, ModelExchange);
