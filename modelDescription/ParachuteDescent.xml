<?xml version="1.0" encoding="UTF-8"?>
<!-- ParachuteDescent's own variables and its two canopies, a drogue and a main (the canopy and
     over-inflation blocks, modelDescription/blocks/, each included twice with a prefix and
     the default design's start values): the source of the FMU's variables. The generator
     (fmi-layer's generate, run by build.rs) assembles it into the complete
     modelDescription.xml and generates the value references, start values, variable table
     and parameter record the code uses. Edit here, never in the code. The start values are
     the reference descent of the documentation: a 500 kg vehicle released at 3000 m at
     80 m/s forward, a conical-ribbon drogue, a ringsail main in two reefed stages triggered at
     1500 m, the standard atmosphere and a wind profile. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="ParachuteDescent"
  guid="{3746543d-6049-4eef-b155-e59502e9505c}"
  description="A descent from release to touchdown: a point mass m under a drogue and a main canopy, each of them the canopy of Mohaghegh and Jahannama (Table 1, Eq. 2, 3 and 8 per reefed stage, with over-inflation), in a ground frame (x east, y north, h up); m*dv/dt = -m*g*e_h - 0.5*rho(h)*(CDA_v + sum of the canopies' (CDA)(t))*|u|*u, u = v - w(h); constant density or the U.S. Standard Atmosphere 1976; a piecewise-linear wind. Every event (line stretches, the trigger, cuts, fill ends, wind levels, layer bases, touchdown) is located exactly."
  author="Parachute FMU developers"
  version="0.1.0"
  license="MIT OR Apache-2.0"
  generationTool="parachute (Rust)"
  variableNamingConvention="flat"
  numberOfEventIndicators="8">

  <!-- Model Exchange: states x, y, h, v_x, v_y, v_z; time events at each line stretch, the
       time trigger, each cut, fill end and over-inflation's end; eight event indicators. -->
  <ModelExchange
    modelIdentifier="ParachuteDescent"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>

  <!-- Co-Simulation: the whole descent is computed at initialization, every event located
       exactly; a step samples it, and the step that reaches touchdown ends there. -->
  <CoSimulation
    modelIdentifier="ParachuteDescent"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>

  <UnitDefinitions>
    <Unit name="1"/>
    <Unit name="K"/>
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
    <Category name="logEvents" description="Line stretches, the trigger, cuts, fill ends, peaks and touchdown as they are passed"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusError" description="Errors: bad input, calls in the wrong state (always logged)"/>
    <Category name="logCalls" description="Every fmi2 call with its arguments"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="200" stepSize="0.1"/>

  <ModelVariables>
    <ScalarVariable name="time" causality="independent" variability="continuous" description="Simulation time; the experiment's start time is the release (time since release is t - startTime)">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="m" causality="parameter" variability="fixed" initial="exact" description="Mass of the vehicle and its canopies m (&gt; 0); each canopy that is sized by Eq. 8 is sized for it">
      <Real unit="kg" start="500" min="1e-3" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="g" causality="parameter" variability="fixed" initial="exact" description="Gravity acceleration g (&gt; 0), along -h; each canopy is sized by Eq. 8 for it">
      <Real unit="m/s2" start="9.80665" min="1e-3" max="1e3"/>
    </ScalarVariable>
    <ScalarVariable name="CDA_v" causality="parameter" variability="fixed" initial="exact" description="The vehicle's own drag area (&gt;= 0), pulling from release on">
      <Real unit="m2" start="0.5" min="0" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="h0" causality="parameter" variability="fixed" initial="exact" description="Release altitude above the ground h0 (&gt; 0)">
      <Real unit="m" start="3000" min="1e-3" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="v_x0" causality="parameter" variability="fixed" initial="exact" description="Velocity at release, east component">
      <Real unit="m/s" start="80" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="v_y0" causality="parameter" variability="fixed" initial="exact" description="Velocity at release, north component">
      <Real unit="m/s" start="0" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="v_z0" causality="parameter" variability="fixed" initial="exact" description="Velocity at release, up component (negative: falling)">
      <Real unit="m/s" start="-10" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="atmosphere" causality="parameter" variability="fixed" initial="exact" description="The air: 0 constant density rho_const (the paper's); 1 the U.S. Standard Atmosphere 1976 from the ground elevation h_ground up to 86 km, with the temperature offset dT">
      <Integer start="1" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="rho_const" causality="parameter" variability="fixed" initial="exact" description="Air density (&gt; 0) when atmosphere = 0">
      <Real unit="kg/m3" start="1.225" min="1e-5" max="1e2"/>
    </ScalarVariable>
    <ScalarVariable name="h_ground" causality="parameter" variability="fixed" initial="exact" description="Ground elevation above sea level, the altitude of h = 0 in the standard atmosphere (atmosphere = 1)">
      <Real unit="m" start="0" min="-5000" max="86000"/>
    </ScalarVariable>
    <ScalarVariable name="dT" causality="parameter" variability="fixed" initial="exact" description="Temperature offset of the day (atmosphere = 1): the temperature is the standard's plus dT at the standard's pressure, rho = p/(R*T)">
      <Real unit="K" start="0" min="-150" max="150"/>
    </ScalarVariable>
    <ScalarVariable name="wind_levels" causality="parameter" variability="fixed" initial="exact" description="Number of wind levels (0 to 8): the wind is linear in h between levels wind_h_k and constant below the lowest and above the highest (OpenRocket's convention); 0 = still air">
      <Integer start="4" min="0" max="8"/>
    </ScalarVariable>
    <ScalarVariable name="wind_h_1" causality="parameter" variability="fixed" initial="exact" description="Altitude above the ground of wind level 1; used when wind_levels &gt;= 1">
      <Real unit="m" start="0" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="wind_e_1" causality="parameter" variability="fixed" initial="exact" description="Wind towards the east at level 1 (the air's velocity, not the direction it comes from)">
      <Real unit="m/s" start="3" min="-300" max="300"/>
    </ScalarVariable>
    <ScalarVariable name="wind_n_1" causality="parameter" variability="fixed" initial="exact" description="Wind towards the north at level 1">
      <Real unit="m/s" start="0" min="-300" max="300"/>
    </ScalarVariable>
    <ScalarVariable name="wind_h_2" causality="parameter" variability="fixed" initial="exact" description="Altitude above the ground of wind level 2 (above wind_h_1); used when wind_levels &gt;= 2">
      <Real unit="m" start="500" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="wind_e_2" causality="parameter" variability="fixed" initial="exact" description="Wind towards the east at level 2 (the air's velocity, not the direction it comes from)">
      <Real unit="m/s" start="8" min="-300" max="300"/>
    </ScalarVariable>
    <ScalarVariable name="wind_n_2" causality="parameter" variability="fixed" initial="exact" description="Wind towards the north at level 2">
      <Real unit="m/s" start="2" min="-300" max="300"/>
    </ScalarVariable>
    <ScalarVariable name="wind_h_3" causality="parameter" variability="fixed" initial="exact" description="Altitude above the ground of wind level 3 (above wind_h_2); used when wind_levels &gt;= 3">
      <Real unit="m" start="1500" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="wind_e_3" causality="parameter" variability="fixed" initial="exact" description="Wind towards the east at level 3 (the air's velocity, not the direction it comes from)">
      <Real unit="m/s" start="12" min="-300" max="300"/>
    </ScalarVariable>
    <ScalarVariable name="wind_n_3" causality="parameter" variability="fixed" initial="exact" description="Wind towards the north at level 3">
      <Real unit="m/s" start="4" min="-300" max="300"/>
    </ScalarVariable>
    <ScalarVariable name="wind_h_4" causality="parameter" variability="fixed" initial="exact" description="Altitude above the ground of wind level 4 (above wind_h_3); used when wind_levels &gt;= 4">
      <Real unit="m" start="3000" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="wind_e_4" causality="parameter" variability="fixed" initial="exact" description="Wind towards the east at level 4 (the air's velocity, not the direction it comes from)">
      <Real unit="m/s" start="15" min="-300" max="300"/>
    </ScalarVariable>
    <ScalarVariable name="wind_n_4" causality="parameter" variability="fixed" initial="exact" description="Wind towards the north at level 4">
      <Real unit="m/s" start="6" min="-300" max="300"/>
    </ScalarVariable>
    <ScalarVariable name="wind_h_5" causality="parameter" variability="fixed" initial="exact" description="Altitude above the ground of wind level 5 (above wind_h_4); used when wind_levels &gt;= 5">
      <Real unit="m" start="4000" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="wind_e_5" causality="parameter" variability="fixed" initial="exact" description="Wind towards the east at level 5 (the air's velocity, not the direction it comes from)">
      <Real unit="m/s" start="15" min="-300" max="300"/>
    </ScalarVariable>
    <ScalarVariable name="wind_n_5" causality="parameter" variability="fixed" initial="exact" description="Wind towards the north at level 5">
      <Real unit="m/s" start="6" min="-300" max="300"/>
    </ScalarVariable>
    <ScalarVariable name="wind_h_6" causality="parameter" variability="fixed" initial="exact" description="Altitude above the ground of wind level 6 (above wind_h_5); used when wind_levels &gt;= 6">
      <Real unit="m" start="5000" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="wind_e_6" causality="parameter" variability="fixed" initial="exact" description="Wind towards the east at level 6 (the air's velocity, not the direction it comes from)">
      <Real unit="m/s" start="15" min="-300" max="300"/>
    </ScalarVariable>
    <ScalarVariable name="wind_n_6" causality="parameter" variability="fixed" initial="exact" description="Wind towards the north at level 6">
      <Real unit="m/s" start="6" min="-300" max="300"/>
    </ScalarVariable>
    <ScalarVariable name="wind_h_7" causality="parameter" variability="fixed" initial="exact" description="Altitude above the ground of wind level 7 (above wind_h_6); used when wind_levels &gt;= 7">
      <Real unit="m" start="7000" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="wind_e_7" causality="parameter" variability="fixed" initial="exact" description="Wind towards the east at level 7 (the air's velocity, not the direction it comes from)">
      <Real unit="m/s" start="15" min="-300" max="300"/>
    </ScalarVariable>
    <ScalarVariable name="wind_n_7" causality="parameter" variability="fixed" initial="exact" description="Wind towards the north at level 7">
      <Real unit="m/s" start="6" min="-300" max="300"/>
    </ScalarVariable>
    <ScalarVariable name="wind_h_8" causality="parameter" variability="fixed" initial="exact" description="Altitude above the ground of wind level 8 (above wind_h_7); used when wind_levels &gt;= 8">
      <Real unit="m" start="10000" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="wind_e_8" causality="parameter" variability="fixed" initial="exact" description="Wind towards the east at level 8 (the air's velocity, not the direction it comes from)">
      <Real unit="m/s" start="15" min="-300" max="300"/>
    </ScalarVariable>
    <ScalarVariable name="wind_n_8" causality="parameter" variability="fixed" initial="exact" description="Wind towards the north at level 8">
      <Real unit="m/s" start="6" min="-300" max="300"/>
    </ScalarVariable>
    <Include block="Canopy" prefix="drogue_" start="canopy=2 use_D0=true D0_user=2.5 V_s=7"/>
    <Include block="Overshoot" prefix="drogue_"/>
    <ScalarVariable name="drogue_used" causality="parameter" variability="fixed" initial="exact" description="true: the drogue stretches its lines drogue_t_deploy after release; false: no drogue (its variables are then unused and its outputs 0)">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="drogue_rho_s" causality="parameter" variability="fixed" initial="exact" description="Air density (&gt; 0) that Eq. 8 sizes the drogue for (unless drogue_use_D0)">
      <Real unit="kg/m3" start="1.225" min="1e-5" max="1e2"/>
    </ScalarVariable>
    <ScalarVariable name="drogue_t_deploy" causality="parameter" variability="fixed" initial="exact" description="The drogue's line stretch after release (&gt;= 0)">
      <Real unit="s" start="1" min="0" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="drogue_release" causality="parameter" variability="fixed" initial="exact" description="true: the drogue is cut away at the main's line stretch (it pulls through the main's lag); false: it stays on to touchdown">
      <Boolean start="true"/>
    </ScalarVariable>
    <Include block="Canopy" prefix="main_" start="canopy=5 V_s=7 reef_stages=2 reef_time_1=3 reef_time_2=6 reef_time_3=9"/>
    <Include block="Overshoot" prefix="main_" start="Cx=1.1 t_x=0.5"/>
    <ScalarVariable name="main_rho_s" causality="parameter" variability="fixed" initial="exact" description="Air density (&gt; 0) that Eq. 8 sizes the main for (unless main_use_D0)">
      <Real unit="kg/m3" start="1.225" min="1e-5" max="1e2"/>
    </ScalarVariable>
    <ScalarVariable name="main_trigger" causality="parameter" variability="fixed" initial="exact" description="What triggers the main: 0 the time main_t_trigger after release; 1 the fall of h through main_h_trigger (located exactly; h0 at or below it is refused at initialization)">
      <Integer start="1" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="main_t_trigger" causality="parameter" variability="fixed" initial="exact" description="Trigger instant of the main after release (&gt;= 0) when main_trigger = 0">
      <Real unit="s" start="10" min="0" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="main_h_trigger" causality="parameter" variability="fixed" initial="exact" description="Trigger altitude above the ground of the main (&gt; 0) when main_trigger = 1">
      <Real unit="m" start="1500" min="1e-3" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="main_lag" causality="parameter" variability="fixed" initial="exact" description="Time from the main's trigger to its line stretch (&gt;= 0)">
      <Real unit="s" start="1" min="0" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="x" causality="output" variability="continuous" initial="calculated" description="East position x from the release point (a state)">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y" causality="output" variability="continuous" initial="calculated" description="North position y from the release point (a state)">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="h" causality="output" variability="continuous" initial="calculated" description="Altitude above the ground h (a state)">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_x" causality="output" variability="continuous" initial="calculated" description="Velocity, east component (a state)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_y" causality="output" variability="continuous" initial="calculated" description="Velocity, north component (a state)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_z" causality="output" variability="continuous" initial="calculated" description="Velocity, up component (a state)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rho" causality="output" variability="continuous" initial="calculated" description="Air density at the vehicle rho(h)">
      <Real unit="kg/m3"/>
    </ScalarVariable>
    <ScalarVariable name="drogue_F_D" causality="output" variability="continuous" initial="calculated" description="Drag force of the drogue F_D = 0.5*rho*(CDA)(t)*|u|^2, u = v - w(h) the velocity relative to the air; 0 while stowed and once cut away">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="drogue_CDA" causality="output" variability="continuous" initial="calculated" description="Drag area of the drogue (CDA)(t) (Eq. 3 of the stage in progress, with its over-inflation); 0 while stowed and once cut away">
      <Real unit="m2"/>
    </ScalarVariable>
    <ScalarVariable name="drogue_phase" causality="output" variability="discrete" initial="calculated" description="Phase of the drogue: 0 stowed, 1 filling (a stage), 2 inflated (the full canopy, filled), 3 reefed (a reefed stage filled, holding or returning to its drag area until its cut), 4 released (cut away)">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="drogue_t_ls" causality="output" variability="discrete" initial="calculated" description="Line stretch of the drogue, since release; 0 before it">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="drogue_h_ls" causality="output" variability="discrete" initial="calculated" description="Altitude of the drogue's line stretch; 0 before it">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="drogue_V_ls" causality="output" variability="discrete" initial="calculated" description="Airspeed |u| at the drogue's line stretch, which gives its first stage's fill time (Eq. 2); 0 before it">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="drogue_F_max" causality="output" variability="continuous" initial="calculated" description="Opening shock of the drogue: the running maximum of its F_D (the largest of its stages' peaks), located exactly in Co-Simulation; 0 before line stretch">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="drogue_t_O" causality="output" variability="continuous" initial="calculated" description="Instant of drogue_F_max, measured from the drogue's line stretch">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="main_F_D" causality="output" variability="continuous" initial="calculated" description="Drag force of the main F_D = 0.5*rho*(CDA)(t)*|u|^2, u = v - w(h) the velocity relative to the air; 0 while stowed and once cut away">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="main_CDA" causality="output" variability="continuous" initial="calculated" description="Drag area of the main (CDA)(t) (Eq. 3 of the stage in progress, with its over-inflation); 0 while stowed and once cut away">
      <Real unit="m2"/>
    </ScalarVariable>
    <ScalarVariable name="main_phase" causality="output" variability="discrete" initial="calculated" description="Phase of the main: 0 stowed, 1 filling (a stage), 2 inflated (the full canopy, filled), 3 reefed (a reefed stage filled, holding or returning to its drag area until its cut), 4 released (cut away)">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="main_t_ls" causality="output" variability="discrete" initial="calculated" description="Line stretch of the main, since release; 0 before it">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="main_h_ls" causality="output" variability="discrete" initial="calculated" description="Altitude of the main's line stretch; 0 before it">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="main_V_ls" causality="output" variability="discrete" initial="calculated" description="Airspeed |u| at the main's line stretch, which gives its first stage's fill time (Eq. 2); 0 before it">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="main_F_max" causality="output" variability="continuous" initial="calculated" description="Opening shock of the main: the running maximum of its F_D (the largest of its stages' peaks), located exactly in Co-Simulation; 0 before line stretch">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="main_t_O" causality="output" variability="continuous" initial="calculated" description="Instant of main_F_max, measured from the main's line stretch">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="touchdown" causality="output" variability="discrete" initial="calculated" description="true from the touchdown (h = 0, located exactly) on: Co-Simulation ends there, Model Exchange asks to terminate">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="t_td" causality="output" variability="discrete" initial="calculated" description="Touchdown instant since release; 0 until touchdown">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="x_td" causality="output" variability="discrete" initial="calculated" description="East position of the touchdown; 0 until touchdown">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_td" causality="output" variability="discrete" initial="calculated" description="North position of the touchdown; 0 until touchdown">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_td" causality="output" variability="discrete" initial="calculated" description="Speed over the ground at touchdown |v|; 0 until touchdown">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_z_td" causality="output" variability="discrete" initial="calculated" description="Vertical velocity at touchdown (negative); 0 until touchdown">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(x)" causality="local" variability="continuous" initial="calculated" description="Derivative of the state x: dx/dt = v_x">
      <Real unit="m/s" derivative="x"/>
    </ScalarVariable>
    <ScalarVariable name="der(y)" causality="local" variability="continuous" initial="calculated" description="Derivative of the state y: dy/dt = v_y">
      <Real unit="m/s" derivative="y"/>
    </ScalarVariable>
    <ScalarVariable name="der(h)" causality="local" variability="continuous" initial="calculated" description="Derivative of the state h: dh/dt = v_z">
      <Real unit="m/s" derivative="h"/>
    </ScalarVariable>
    <ScalarVariable name="der(v_x)" causality="local" variability="continuous" initial="calculated" description="Derivative of the state v_x: -0.5*rho*(CDA_v + the canopies' (CDA))*|u|*u_east/m">
      <Real unit="m/s2" derivative="v_x"/>
    </ScalarVariable>
    <ScalarVariable name="der(v_y)" causality="local" variability="continuous" initial="calculated" description="Derivative of the state v_y: -0.5*rho*(CDA_v + the canopies' (CDA))*|u|*u_north/m">
      <Real unit="m/s2" derivative="v_y"/>
    </ScalarVariable>
    <ScalarVariable name="der(v_z)" causality="local" variability="continuous" initial="calculated" description="Derivative of the state v_z: -0.5*rho*(CDA_v + the canopies' (CDA))*|u|*u_up/m - g">
      <Real unit="m/s2" derivative="v_z"/>
    </ScalarVariable>
    <ScalarVariable name="z_touchdown" causality="local" variability="continuous" initial="calculated" description="Event indicator 1 (Model Exchange): h: its fall through 0 is the touchdown; -1 after it. Each keeps the sign the importer last saw across an event">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="z_below" causality="local" variability="continuous" initial="calculated" description="Event indicator 2 (Model Exchange): h minus the next kink below (a wind level or an atmosphere layer base), whose fall through 0 is the crossing; 1 when none lies below. Each keeps the sign the importer last saw across an event">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="z_above" causality="local" variability="continuous" initial="calculated" description="Event indicator 3 (Model Exchange): the next kink above minus h while rising, whose fall through 0 is the crossing; 1 when not rising or none lies above. Each keeps the sign the importer last saw across an event">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="z_trigger" causality="local" variability="continuous" initial="calculated" description="Event indicator 4 (Model Exchange): h - main_h_trigger until the main's altitude trigger (its fall through 0); 1 for a time trigger or once triggered. Each keeps the sign the importer last saw across an event">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="z_apex" causality="local" variability="continuous" initial="calculated" description="Event indicator 5 (Model Exchange): v_z while rising (its fall through 0 is the apex); -1 once falling. Each keeps the sign the importer last saw across an event">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="z_top" causality="local" variability="continuous" initial="calculated" description="Event indicator 6 (Model Exchange): the atmosphere's top (86 km above sea level) minus h while rising; 1 otherwise. Each keeps the sign the importer last saw across an event">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="drogue_z_peak" causality="local" variability="continuous" initial="calculated" description="Event indicator 7 (Model Exchange): the drogue's dF_D/dt while a stage fills or returns from its over-inflation (its fall through 0 is a peak of its F_D); -1 or 1 (the sign the importer last saw) while it holds its area, is stowed or cut away. Each keeps the sign the importer last saw across an event">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="main_z_peak" causality="local" variability="continuous" initial="calculated" description="Event indicator 8 (Model Exchange): the main's dF_D/dt, as drogue_z_peak. Each keeps the sign the importer last saw across an event">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="in_validity_range" causality="output" variability="discrete" initial="calculated" description="true unless a canopy's opening left the range Eq. 2 is validated for: a line stretch at an airspeed outside 46 to 152 m/s, or a design mass ratio rho_s*(CDA)0^1.5/m above 10 (the call where it happens returns Warning and says which in logStatusWarning). The model computes the same either way">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <!-- Exact dependencies on the states (time is implicit), by name: the air at the vehicle depends on h, the airspeed on the velocity and (through the wind) on h. -->
    <Outputs>
      <Unknown name="x" dependencies="x" dependenciesKind="constant"/>
      <Unknown name="y" dependencies="y" dependenciesKind="constant"/>
      <Unknown name="h" dependencies="h" dependenciesKind="constant"/>
      <Unknown name="v_x" dependencies="v_x" dependenciesKind="constant"/>
      <Unknown name="v_y" dependencies="v_y" dependenciesKind="constant"/>
      <Unknown name="v_z" dependencies="v_z" dependenciesKind="constant"/>
      <Unknown name="rho" dependencies="h" dependenciesKind="dependent"/>
      <Unknown name="drogue_F_D" dependencies="h v_x v_y v_z" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown name="drogue_F_max" dependencies="h v_x v_y v_z" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown name="drogue_F_max_1" dependencies="h v_x v_y v_z" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown name="drogue_F_max_2" dependencies="h v_x v_y v_z" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown name="drogue_F_max_3" dependencies="h v_x v_y v_z" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown name="drogue_F_max_4" dependencies="h v_x v_y v_z" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown name="drogue_CDA" dependencies="" dependenciesKind=""/>
      <Unknown name="drogue_phase" dependencies="" dependenciesKind=""/>
      <Unknown name="drogue_stage" dependencies="" dependenciesKind=""/>
      <Unknown name="drogue_t_ls" dependencies="" dependenciesKind=""/>
      <Unknown name="drogue_h_ls" dependencies="" dependenciesKind=""/>
      <Unknown name="drogue_V_ls" dependencies="" dependenciesKind=""/>
      <Unknown name="drogue_t_O" dependencies="" dependenciesKind=""/>
      <Unknown name="drogue_t_O_1" dependencies="" dependenciesKind=""/>
      <Unknown name="drogue_t_O_2" dependencies="" dependenciesKind=""/>
      <Unknown name="drogue_t_O_3" dependencies="" dependenciesKind=""/>
      <Unknown name="drogue_t_O_4" dependencies="" dependenciesKind=""/>
      <Unknown name="main_F_D" dependencies="h v_x v_y v_z" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown name="main_F_max" dependencies="h v_x v_y v_z" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown name="main_F_max_1" dependencies="h v_x v_y v_z" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown name="main_F_max_2" dependencies="h v_x v_y v_z" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown name="main_F_max_3" dependencies="h v_x v_y v_z" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown name="main_F_max_4" dependencies="h v_x v_y v_z" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown name="main_CDA" dependencies="" dependenciesKind=""/>
      <Unknown name="main_phase" dependencies="" dependenciesKind=""/>
      <Unknown name="main_stage" dependencies="" dependenciesKind=""/>
      <Unknown name="main_t_ls" dependencies="" dependenciesKind=""/>
      <Unknown name="main_h_ls" dependencies="" dependenciesKind=""/>
      <Unknown name="main_V_ls" dependencies="" dependenciesKind=""/>
      <Unknown name="main_t_O" dependencies="" dependenciesKind=""/>
      <Unknown name="main_t_O_1" dependencies="" dependenciesKind=""/>
      <Unknown name="main_t_O_2" dependencies="" dependenciesKind=""/>
      <Unknown name="main_t_O_3" dependencies="" dependenciesKind=""/>
      <Unknown name="main_t_O_4" dependencies="" dependenciesKind=""/>
      <Unknown name="touchdown" dependencies="" dependenciesKind=""/>
      <Unknown name="t_td" dependencies="" dependenciesKind=""/>
      <Unknown name="x_td" dependencies="" dependenciesKind=""/>
      <Unknown name="y_td" dependencies="" dependenciesKind=""/>
      <Unknown name="v_td" dependencies="" dependenciesKind=""/>
      <Unknown name="v_z_td" dependencies="" dependenciesKind=""/>
      <Unknown name="in_validity_range" dependencies="" dependenciesKind=""/>
    </Outputs>
    <Derivatives>
      <Unknown name="der(x)" dependencies="v_x" dependenciesKind="constant"/>
      <Unknown name="der(y)" dependencies="v_y" dependenciesKind="constant"/>
      <Unknown name="der(h)" dependencies="v_z" dependenciesKind="constant"/>
      <Unknown name="der(v_x)" dependencies="h v_x v_y v_z" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown name="der(v_y)" dependencies="h v_x v_y v_z" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown name="der(v_z)" dependencies="h v_x v_y v_z" dependenciesKind="dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown name="drogue_D0"/>
      <Unknown name="drogue_CD0"/>
      <Unknown name="drogue_n"/>
      <Unknown name="drogue_beta"/>
      <Unknown name="drogue_CDA0"/>
      <Unknown name="main_D0"/>
      <Unknown name="main_CD0"/>
      <Unknown name="main_n"/>
      <Unknown name="main_beta"/>
      <Unknown name="main_CDA0"/>
      <Unknown name="x"/>
      <Unknown name="y"/>
      <Unknown name="h"/>
      <Unknown name="v_x"/>
      <Unknown name="v_y"/>
      <Unknown name="v_z"/>
      <Unknown name="rho"/>
      <Unknown name="drogue_F_D"/>
      <Unknown name="drogue_F_max"/>
      <Unknown name="drogue_F_max_1"/>
      <Unknown name="drogue_F_max_2"/>
      <Unknown name="drogue_F_max_3"/>
      <Unknown name="drogue_F_max_4"/>
      <Unknown name="drogue_CDA"/>
      <Unknown name="drogue_phase"/>
      <Unknown name="drogue_stage"/>
      <Unknown name="drogue_t_ls"/>
      <Unknown name="drogue_h_ls"/>
      <Unknown name="drogue_V_ls"/>
      <Unknown name="drogue_t_O"/>
      <Unknown name="drogue_t_O_1"/>
      <Unknown name="drogue_t_O_2"/>
      <Unknown name="drogue_t_O_3"/>
      <Unknown name="drogue_t_O_4"/>
      <Unknown name="main_F_D"/>
      <Unknown name="main_F_max"/>
      <Unknown name="main_F_max_1"/>
      <Unknown name="main_F_max_2"/>
      <Unknown name="main_F_max_3"/>
      <Unknown name="main_F_max_4"/>
      <Unknown name="main_CDA"/>
      <Unknown name="main_phase"/>
      <Unknown name="main_stage"/>
      <Unknown name="main_t_ls"/>
      <Unknown name="main_h_ls"/>
      <Unknown name="main_V_ls"/>
      <Unknown name="main_t_O"/>
      <Unknown name="main_t_O_1"/>
      <Unknown name="main_t_O_2"/>
      <Unknown name="main_t_O_3"/>
      <Unknown name="main_t_O_4"/>
      <Unknown name="touchdown"/>
      <Unknown name="t_td"/>
      <Unknown name="x_td"/>
      <Unknown name="y_td"/>
      <Unknown name="v_td"/>
      <Unknown name="v_z_td"/>
      <Unknown name="in_validity_range"/>
      <Unknown name="der(x)"/>
      <Unknown name="der(y)"/>
      <Unknown name="der(h)"/>
      <Unknown name="der(v_x)"/>
      <Unknown name="der(v_y)"/>
      <Unknown name="der(v_z)"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
