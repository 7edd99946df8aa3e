//! Parachute.fmu's binary: the model's 44 FMI 2.0 functions under their C names.
parachute::export_fmi2!(parachute::model::ParachuteModel: CoSimulation, ModelExchange);
