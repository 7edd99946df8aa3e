<?xml version="1.0" encoding="UTF-8"?>
<!-- ParachuteForce's own variables and its canopy: the source of the FMU's variables. The generator (fmi-layer's generate, run by
     build.rs) assembles it into the complete modelDescription.xml: the canopy block
     (modelDescription/blocks/Canopy.xml) where it is included, every variable numbered by
     position, the names in ModelStructure as indices; and it generates the value references,
     start values, variable table and parameter record the code uses. Edit here, never in the
     code. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="ParachuteForce"
  guid="{209af2d3-e021-4515-8030-7a8e1317e4ad}"
  description="The canopy of Mohaghegh and Jahannama as a force element for a vehicle model: the air-relative velocity v of the attachment point and the density rho in, the drag force F = -0.5*rho*(CDA)(t)*|v|*v out. Line stretch t_ls is the first instant at which deploy is true (and |v| &gt; 0); t_f = n*D0/|v(t_ls)| (Eq. 2); (CDA)(t) = (CDA)_i + ((CDA)0 - (CDA)_i)*((t - t_ls)/t_f)^beta while filling (Eq. 3); D0 sized by Eq. 8 for m, g, rho_s and V_s."
  author="Parachute FMU developers"
  version="0.1.0"
  license="MIT OR Apache-2.0"
  generationTool="parachute (Rust)"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <!-- Model Exchange: no continuous states; a time event at t_ls + t_f; deploy is a discrete
       input, taken in event mode. -->
  <ModelExchange
    modelIdentifier="ParachuteForce"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>

  <!-- Co-Simulation: inputs held over a step, or straight lines with first-order input
       derivatives; the end of filling is a breakpoint inside a step. -->
  <CoSimulation
    modelIdentifier="ParachuteForce"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="1"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>

  <UnitDefinitions>
    <Unit name="1"/>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="m2"><BaseUnit m="2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logEvents" description="End of filling, opening shock and steady instant as they are passed"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusError" description="Errors: bad input, calls in the wrong state (always logged)"/>
    <Category name="logCalls" description="Every fmi2 call with its arguments"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>

  <ModelVariables>
    <ScalarVariable name="time" causality="independent" variability="continuous" description="Simulation time">
      <Real unit="s"/>
    </ScalarVariable>
    <Include block="Canopy" prefix=""/>
    <Include block="Overshoot" prefix=""/>
    <ScalarVariable name="m" causality="parameter" variability="fixed" initial="exact" description="Suspended mass m (&gt; 0) that Eq. 8 sizes the canopy for">
      <Real unit="kg" start="100" min="1e-3" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="rho_s" causality="parameter" variability="fixed" initial="exact" description="Air density rho_s (&gt; 0) that Eq. 8 sizes the canopy for (the input rho drives the force)">
      <Real unit="kg/m3" start="1.2" min="1e-5" max="1e2"/>
    </ScalarVariable>
    <ScalarVariable name="g" causality="parameter" variability="fixed" initial="exact" description="Gravity acceleration g (&gt; 0) that Eq. 8 sizes the canopy for">
      <Real unit="m/s2" start="9.81" min="1e-3" max="1e3"/>
    </ScalarVariable>
    <ScalarVariable name="v_x" causality="input" variability="continuous" description="Air-relative velocity of the attachment point, x component, in the master's right-handed frame">
      <Real unit="m/s" start="0" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="v_y" causality="input" variability="continuous" description="Air-relative velocity of the attachment point, y component">
      <Real unit="m/s" start="0" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="v_z" causality="input" variability="continuous" description="Air-relative velocity of the attachment point, z component (the start value is the paper's drop at V0 = 100 m/s with z downwards)">
      <Real unit="m/s" start="100" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="rho" causality="input" variability="continuous" description="Air density at the canopy (&gt;= 0; 0 pulls nothing), e.g. from an atmosphere model">
      <Real unit="kg/m3" start="1.2" min="0" max="1e2"/>
    </ScalarVariable>
    <ScalarVariable name="deploy" causality="input" variability="discrete" description="Deployment trigger: line stretch is the first instant at which deploy is true and the airspeed |v| is not 0 (start true: line stretch at the start time); once deployed the canopy stays deployed and a later false changes nothing">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="F_x" causality="output" variability="continuous" initial="calculated" description="Drag force on the vehicle, x component: F = -0.5*rho*(CDA)(t)*|v|*v">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_y" causality="output" variability="continuous" initial="calculated" description="Drag force on the vehicle, y component">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_z" causality="output" variability="continuous" initial="calculated" description="Drag force on the vehicle, z component">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_D" causality="output" variability="continuous" initial="calculated" description="Magnitude of the drag force F_D = 0.5*rho*(CDA)(t)*|v|^2 (Eq. 4)">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="CDA" causality="output" variability="continuous" initial="calculated" description="Drag area (CDA)(t) (Eq. 3 of the stage in progress); 0 while stowed and once released">
      <Real unit="m2"/>
    </ScalarVariable>
    <ScalarVariable name="phase" causality="output" variability="discrete" initial="calculated" description="0 stowed, 1 filling (a stage), 2 inflated (the full canopy, filled), 3 reefed (a reefed stage filled, holding its drag area until its cut), 4 released">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="t_ls" causality="output" variability="discrete" initial="calculated" description="Instant of line stretch t_ls; 0 while stowed">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="t_f" causality="output" variability="discrete" initial="calculated" description="Filling time of the first stage t_f = n*D0/|v(t_ls)| (Eq. 2; with reefing, n is reef_n_1); 0 while stowed">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="F_max" causality="output" variability="continuous" initial="calculated" description="Opening shock: the running maximum of F_D since line stretch (a rise of less than 1e-12 of it is rounding, not a new maximum), located exactly on the input path in Co-Simulation; in Model Exchange over the accepted points (completed integrator steps and events); 0 while stowed">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="t_O" causality="output" variability="continuous" initial="calculated" description="Instant at which F_max was reached, measured from line stretch; 0 while stowed">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="in_validity_range" causality="output" variability="discrete" initial="calculated" description="true unless the opening left the range Eq. 2 is validated for: a line stretch at an airspeed outside 46 to 152 m/s, or a design mass ratio rho_s*(CDA)0^1.5/m above 10 (the call where it happens returns Warning and says which in logStatusWarning); a later reefed stage that starts outside 46 to 152 m/s with the canopy's n is warned about at its cut and leaves this flag as it is: a reefed design's fill constants are the user's, from tests. The model computes the same either way">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="release" causality="input" variability="discrete" description="Release (cut-away) trigger: from the first instant at which release is true the canopy is gone and the force is exactly 0 for good (once released, a later false changes nothing); released before line stretch, the canopy never opens. F_max and the stages' peaks keep what they saw">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <!-- Exact dependencies on the inputs v_x, v_y, v_z, rho, deploy and release (time is
         implicit), by name: deploy acts through a pending line stretch, v through t_f; t_O is 0
         at line stretch whether pending or not, so it does not depend on deploy. A pending release
         zeroes the force (F, F_D, CDA, phase) and, pending at the same instant as a line stretch,
         keeps the canopy stowed (F_max, t_f, stage); it only lowers F_D, so no peak's instant
         depends on it. A later stage's peak (F_max_2..4) depends on the airspeed and density only:
         a line stretch is long past. -->
    <Outputs>
      <Unknown name="F_x" dependencies="v_x v_y v_z rho deploy release" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown name="F_y" dependencies="v_x v_y v_z rho deploy release" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown name="F_z" dependencies="v_x v_y v_z rho deploy release" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown name="F_D" dependencies="v_x v_y v_z rho deploy release" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown name="CDA" dependencies="deploy release" dependenciesKind="dependent dependent"/>
      <Unknown name="phase" dependencies="deploy release" dependenciesKind="dependent dependent"/>
      <Unknown name="t_ls" dependencies="deploy" dependenciesKind="dependent"/>
      <Unknown name="t_f" dependencies="v_x v_y v_z deploy release" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown name="F_max" dependencies="v_x v_y v_z rho deploy release" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown name="t_O" dependencies="v_x v_y v_z rho" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown name="in_validity_range" dependencies="" dependenciesKind=""/>
      <Unknown name="stage" dependencies="deploy release" dependenciesKind="dependent dependent"/>
      <Unknown name="F_max_1" dependencies="v_x v_y v_z rho deploy release" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown name="F_max_2" dependencies="v_x v_y v_z rho" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown name="F_max_3" dependencies="v_x v_y v_z rho" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown name="F_max_4" dependencies="v_x v_y v_z rho" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown name="t_O_1" dependencies="v_x v_y v_z rho" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown name="t_O_2" dependencies="v_x v_y v_z rho" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown name="t_O_3" dependencies="v_x v_y v_z rho" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown name="t_O_4" dependencies="v_x v_y v_z rho" dependenciesKind="dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown name="D0"/>
      <Unknown name="CD0"/>
      <Unknown name="n"/>
      <Unknown name="beta"/>
      <Unknown name="CDA0"/>
      <Unknown name="F_x"/>
      <Unknown name="F_y"/>
      <Unknown name="F_z"/>
      <Unknown name="F_D"/>
      <Unknown name="CDA"/>
      <Unknown name="phase"/>
      <Unknown name="t_ls"/>
      <Unknown name="t_f"/>
      <Unknown name="F_max"/>
      <Unknown name="t_O"/>
      <Unknown name="in_validity_range"/>
      <Unknown name="stage"/>
      <Unknown name="F_max_1"/>
      <Unknown name="F_max_2"/>
      <Unknown name="F_max_3"/>
      <Unknown name="F_max_4"/>
      <Unknown name="t_O_1"/>
      <Unknown name="t_O_2"/>
      <Unknown name="t_O_3"/>
      <Unknown name="t_O_4"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
