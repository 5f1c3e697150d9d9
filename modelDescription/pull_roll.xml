<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="r2r_pull_roll" guid="{d1387fd0-3f36-2106-49ab-ed9476e7ab77}" description="Unwinder, idler with a load cell, an S-wrap of two driven pull rolls with traction (mu, the second pressed by a nip), idler with a load cell, rewinder (LINES.md §3, §6): the thesis&apos;s web, span lengths from the geometry" generationTool="r2r-web 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="14">
  <ModelExchange modelIdentifier="r2r_pull_roll" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="r2r_pull_roll" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.s">
      <BaseUnit kg="1" m="1" s="-1"/>
    </Unit>
    <Unit name="N/s">
      <BaseUnit kg="1" m="1" s="-3"/>
    </Unit>
    <Unit name="N.s/m2">
      <BaseUnit kg="1" m="-1" s="-1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="Pa.s">
      <BaseUnit kg="1" m="-1" s="-1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="deg">
      <BaseUnit rad="1" factor="0.017453292519943295"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="slack and supercritical episodes, end of run"/>
    <Category name="logStatusWarning" description="calls returning fmi2Warning"/>
    <Category name="logStatusDiscard" description="calls returning fmi2Discard"/>
    <Category name="logStatusError" description="calls returning fmi2Error"/>
    <Category name="logStatusFatal" description="calls returning fmi2Fatal"/>
    <Category name="logAll" description="every message"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="n" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="grid intervals per span">
      <Integer min="2" max="5000" start="50"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="T_unwind" valueReference="2" causality="parameter" variability="fixed" initial="exact" description="wound-in tension of the unwind roll (tension of the web entering span 1)">
      <Real unit="N" min="0" start="30"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="T_init" valueReference="3" causality="parameter" variability="fixed" initial="exact" description="initial elastic tension of every span">
      <Real unit="N" start="30"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="v0" valueReference="4" causality="parameter" variability="fixed" initial="exact" description="initial surface speed of every roll">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="control_mode" valueReference="5" causality="parameter" variability="tunable" initial="exact" description="0: external motor torques &lt;roll&gt;.tau, 1: speed regulation to v_ref">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="lambda" valueReference="6" causality="parameter" variability="tunable" initial="exact" description="speed-error decay rate of the speed regulation">
      <Real unit="1/s" min="0" start="10"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="r2r_coupled" valueReference="7" causality="parameter" variability="fixed" initial="exact" description="true: coupled roll/tension dynamics; false: prescribed transport at v_ref">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="inertia_rate_term" valueReference="8" causality="parameter" variability="fixed" initial="exact" description="true keeps the seed&apos;s -(dJ/dt)*Omega term in the winder equations">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="radius_coupling" valueReference="9" causality="parameter" variability="fixed" initial="exact" description="winder contact points move with the radius">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="friction_eps" valueReference="10" causality="parameter" variability="fixed" initial="exact" description="regularisation of sgn(Omega) in the Coulomb friction">
      <Real unit="rad/s" min="0" start="0.001"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="rtol" valueReference="11" causality="parameter" variability="fixed" initial="exact" description="integrator relative tolerance (the importer&apos;s tolerance replaces it when given)">
      <Real unit="1" min="0" max="1" start="1e-6"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="integrator" valueReference="12" causality="parameter" variability="fixed" initial="exact" description="integration method: 0 RK4(3) (results independent of the communication step), 1 Dormand-Prince 5(4) (fewer evaluations at tight tolerances; its fast axial modes may then depend on the communication step), 2 Verner 6(5) (6th order, stable on the imaginary axis almost as far as RK4: on coarse string grids fewer evaluations and much smaller errors; on fine grids, n = 200, the top string mode holds its step and it needs more)">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="string_model" valueReference="13" causality="parameter" variability="fixed" initial="exact" description="string discretisation: 0 the grid of n intervals per span, 1 K sine modes per span on the span&apos;s length (docs/model.md, The modal string)">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="K" valueReference="14" causality="parameter" variability="fixed" initial="exact" description="sine modes per span of the modal string (string_model = 1)">
      <Integer min="1" max="200" start="8"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="web.E" valueReference="15" causality="parameter" variability="fixed" initial="exact" description="Young&apos;s modulus of the web">
      <Real unit="Pa" min="0" start="117000000000"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="web.h" valueReference="16" causality="parameter" variability="fixed" initial="exact" description="web thickness">
      <Real unit="m" min="0" start="0.000275"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="web.b" valueReference="17" causality="parameter" variability="fixed" initial="exact" description="web width">
      <Real unit="m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="web.rho" valueReference="18" causality="parameter" variability="fixed" initial="exact" description="web density">
      <Real unit="kg/m3" min="0" start="8190"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="web.D" valueReference="19" causality="parameter" variability="fixed" initial="exact" description="Kelvin-Voigt material damping of the web">
      <Real unit="N.s" min="0" start="100"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="web.d" valueReference="20" causality="parameter" variability="fixed" initial="exact" description="transverse air damping of the web">
      <Real unit="N.s/m2" min="0" start="0"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="web.sigma_air" valueReference="21" causality="parameter" variability="fixed" initial="exact" description="combined rms roughness of web and rolls: the air film scales the friction by clamp((3*sigma_air - h_air)/(2*sigma_air), 0, 1) (LINES.md §3)">
      <Real unit="m" min="0" start="2e-6"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="web.eta_air" valueReference="22" causality="parameter" variability="fixed" initial="exact" description="viscosity of the entrained air">
      <Real unit="Pa.s" min="0" start="1.8e-5"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="unwinder.R0" valueReference="23" causality="parameter" variability="fixed" initial="exact" description="initial radius">
      <Real unit="m" min="0" start="0.15"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="unwinder.e" valueReference="24" causality="parameter" variability="fixed" initial="exact" description="eccentricity (out-of-roundness) of the roll">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="unwinder.C" valueReference="25" causality="parameter" variability="tunable" initial="exact" description="Coulomb friction torque">
      <Real unit="N.m" min="0" start="0.004"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="unwinder.b_v" valueReference="26" causality="parameter" variability="tunable" initial="exact" description="viscous friction coefficient">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="unwinder.Rc" valueReference="27" causality="parameter" variability="fixed" initial="exact" description="core radius">
      <Real unit="m" min="0" start="0.04"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="unwinder.rho_r" valueReference="28" causality="parameter" variability="fixed" initial="exact" description="core density">
      <Real unit="kg/m3" min="0" start="8050"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="unwinder.W" valueReference="29" causality="parameter" variability="fixed" initial="exact" description="roll width">
      <Real unit="m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="unwinder.x" valueReference="30" causality="parameter" variability="fixed" initial="exact" description="x of the roll&apos;s centre (a dancer&apos;s: at q = 0) in the schematic&apos;s plane">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="unwinder.y" valueReference="31" causality="parameter" variability="fixed" initial="exact" description="y of the roll&apos;s centre (y up; a dancer&apos;s: at q = 0)">
      <Real unit="m" start="0.45"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="idler1.R0" valueReference="32" causality="parameter" variability="fixed" initial="exact" description="radius">
      <Real unit="m" min="0" start="0.038"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="idler1.e" valueReference="33" causality="parameter" variability="fixed" initial="exact" description="eccentricity (out-of-roundness) of the roll">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="idler1.C" valueReference="34" causality="parameter" variability="tunable" initial="exact" description="Coulomb friction torque">
      <Real unit="N.m" min="0" start="0.004"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="idler1.b_v" valueReference="35" causality="parameter" variability="tunable" initial="exact" description="viscous friction coefficient">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="idler1.J_roll" valueReference="36" causality="parameter" variability="fixed" initial="exact" description="moment of inertia">
      <Real unit="kg.m2" min="0" start="0.001"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="idler1.x" valueReference="37" causality="parameter" variability="fixed" initial="exact" description="x of the roll&apos;s centre (a dancer&apos;s: at q = 0) in the schematic&apos;s plane">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="idler1.y" valueReference="38" causality="parameter" variability="fixed" initial="exact" description="y of the roll&apos;s centre (y up; a dancer&apos;s: at q = 0)">
      <Real unit="m" start="0.7"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="idler1.load_cell_angle" valueReference="39" causality="parameter" variability="fixed" initial="exact" description="the load cell&apos;s measuring axis, degrees from the x axis">
      <Real unit="deg" start="-90"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="idler1.tau_lc" valueReference="40" causality="parameter" variability="fixed" initial="exact" description="first-order lag of the load cell and its amplifier (0: none)">
      <Real unit="s" min="0" start="0"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="pull1.R0" valueReference="41" causality="parameter" variability="fixed" initial="exact" description="radius">
      <Real unit="m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="pull1.e" valueReference="42" causality="parameter" variability="fixed" initial="exact" description="eccentricity (out-of-roundness) of the roll">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="pull1.C" valueReference="43" causality="parameter" variability="tunable" initial="exact" description="Coulomb friction torque">
      <Real unit="N.m" min="0" start="0.004"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="pull1.b_v" valueReference="44" causality="parameter" variability="tunable" initial="exact" description="viscous friction coefficient">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="pull1.J_roll" valueReference="45" causality="parameter" variability="fixed" initial="exact" description="moment of inertia">
      <Real unit="kg.m2" min="0" start="0.02"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="pull1.x" valueReference="46" causality="parameter" variability="fixed" initial="exact" description="x of the roll&apos;s centre (a dancer&apos;s: at q = 0) in the schematic&apos;s plane">
      <Real unit="m" start="1"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="pull1.y" valueReference="47" causality="parameter" variability="fixed" initial="exact" description="y of the roll&apos;s centre (y up; a dancer&apos;s: at q = 0)">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="pull1.mu" valueReference="48" causality="parameter" variability="fixed" initial="exact" description="static friction coefficient between web and roll (LINES.md §3)">
      <Real unit="1" min="0" start="0.2"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="pull1.mu_k" valueReference="49" causality="parameter" variability="fixed" initial="exact" description="kinetic friction coefficient while the web slips (default mu, at most mu)">
      <Real unit="1" min="0" start="0.15"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="pull2.R0" valueReference="50" causality="parameter" variability="fixed" initial="exact" description="radius">
      <Real unit="m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="pull2.e" valueReference="51" causality="parameter" variability="fixed" initial="exact" description="eccentricity (out-of-roundness) of the roll">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="pull2.C" valueReference="52" causality="parameter" variability="tunable" initial="exact" description="Coulomb friction torque">
      <Real unit="N.m" min="0" start="0.004"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="pull2.b_v" valueReference="53" causality="parameter" variability="tunable" initial="exact" description="viscous friction coefficient">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="pull2.J_roll" valueReference="54" causality="parameter" variability="fixed" initial="exact" description="moment of inertia">
      <Real unit="kg.m2" min="0" start="0.02"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="pull2.x" valueReference="55" causality="parameter" variability="fixed" initial="exact" description="x of the roll&apos;s centre (a dancer&apos;s: at q = 0) in the schematic&apos;s plane">
      <Real unit="m" start="0.75"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="pull2.y" valueReference="56" causality="parameter" variability="fixed" initial="exact" description="y of the roll&apos;s centre (y up; a dancer&apos;s: at q = 0)">
      <Real unit="m" start="0.2"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="pull2.mu" valueReference="57" causality="parameter" variability="fixed" initial="exact" description="static friction coefficient between web and roll (LINES.md §3)">
      <Real unit="1" min="0" start="0.2"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="pull2.mu_k" valueReference="58" causality="parameter" variability="fixed" initial="exact" description="kinetic friction coefficient while the web slips (default mu, at most mu)">
      <Real unit="1" min="0" start="0.15"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="idler2.R0" valueReference="59" causality="parameter" variability="fixed" initial="exact" description="radius">
      <Real unit="m" min="0" start="0.038"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="idler2.e" valueReference="60" causality="parameter" variability="fixed" initial="exact" description="eccentricity (out-of-roundness) of the roll">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="idler2.C" valueReference="61" causality="parameter" variability="tunable" initial="exact" description="Coulomb friction torque">
      <Real unit="N.m" min="0" start="0.004"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="idler2.b_v" valueReference="62" causality="parameter" variability="tunable" initial="exact" description="viscous friction coefficient">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="idler2.J_roll" valueReference="63" causality="parameter" variability="fixed" initial="exact" description="moment of inertia">
      <Real unit="kg.m2" min="0" start="0.001"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="idler2.x" valueReference="64" causality="parameter" variability="fixed" initial="exact" description="x of the roll&apos;s centre (a dancer&apos;s: at q = 0) in the schematic&apos;s plane">
      <Real unit="m" start="1.4"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="idler2.y" valueReference="65" causality="parameter" variability="fixed" initial="exact" description="y of the roll&apos;s centre (y up; a dancer&apos;s: at q = 0)">
      <Real unit="m" start="0.05"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="idler2.load_cell_angle" valueReference="66" causality="parameter" variability="fixed" initial="exact" description="the load cell&apos;s measuring axis, degrees from the x axis">
      <Real unit="deg" start="90"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="idler2.tau_lc" valueReference="67" causality="parameter" variability="fixed" initial="exact" description="first-order lag of the load cell and its amplifier (0: none)">
      <Real unit="s" min="0" start="0"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="rewinder.R0" valueReference="68" causality="parameter" variability="fixed" initial="exact" description="initial radius">
      <Real unit="m" min="0" start="0.04"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="rewinder.e" valueReference="69" causality="parameter" variability="fixed" initial="exact" description="eccentricity (out-of-roundness) of the roll">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="rewinder.C" valueReference="70" causality="parameter" variability="tunable" initial="exact" description="Coulomb friction torque">
      <Real unit="N.m" min="0" start="0.004"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="rewinder.b_v" valueReference="71" causality="parameter" variability="tunable" initial="exact" description="viscous friction coefficient">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="rewinder.Rc" valueReference="72" causality="parameter" variability="fixed" initial="exact" description="core radius">
      <Real unit="m" min="0" start="0.04"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="rewinder.rho_r" valueReference="73" causality="parameter" variability="fixed" initial="exact" description="core density">
      <Real unit="kg/m3" min="0" start="8050"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="rewinder.W" valueReference="74" causality="parameter" variability="fixed" initial="exact" description="roll width">
      <Real unit="m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="rewinder.x" valueReference="75" causality="parameter" variability="fixed" initial="exact" description="x of the roll&apos;s centre (a dancer&apos;s: at q = 0) in the schematic&apos;s plane">
      <Real unit="m" start="2.1"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="rewinder.y" valueReference="76" causality="parameter" variability="fixed" initial="exact" description="y of the roll&apos;s centre (y up; a dancer&apos;s: at q = 0)">
      <Real unit="m" start="0.45"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="span[1].L" valueReference="77" causality="parameter" variability="fixed" initial="exact" description="free length of the span">
      <Real unit="m" min="0" start="0.5476823897114093"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="span[1].a0" valueReference="78" causality="parameter" variability="fixed" initial="exact" description="initial displacement amplitude a0*sin(a0_mode*pi*x/L)">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="span[1].a0_mode" valueReference="79" causality="parameter" variability="fixed" initial="exact" description="mode number of the initial displacement">
      <Integer min="1" start="1"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="span[1].b0" valueReference="80" causality="parameter" variability="fixed" initial="exact" description="initial velocity amplitude b0*exp(x/L)*sin(pi*x/L)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="span[1].g_v" valueReference="81" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the transport speed (downstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="span[1].g_c" valueReference="82" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the wave speed (downstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="span[1].g_v_up" valueReference="83" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the transport speed (upstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="span[1].g_c_up" valueReference="84" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the wave speed (upstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="span[1].x_probe" valueReference="85" causality="parameter" variability="tunable" initial="exact" description="position of the movable displacement sensor, fraction of L">
      <Real unit="1" min="0" max="1" start="0.5"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="span[2].L" valueReference="86" causality="parameter" variability="fixed" initial="exact" description="free length of the span">
      <Real unit="m" min="0" start="0.5349355101318288"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="span[2].a0" valueReference="87" causality="parameter" variability="fixed" initial="exact" description="initial displacement amplitude a0*sin(a0_mode*pi*x/L)">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="span[2].a0_mode" valueReference="88" causality="parameter" variability="fixed" initial="exact" description="mode number of the initial displacement">
      <Integer min="1" start="1"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="span[2].b0" valueReference="89" causality="parameter" variability="fixed" initial="exact" description="initial velocity amplitude b0*exp(x/L)*sin(pi*x/L)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="span[2].g_v" valueReference="90" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the transport speed (downstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="span[2].g_c" valueReference="91" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the wave speed (downstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="span[2].g_v_up" valueReference="92" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the transport speed (upstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="span[2].g_c_up" valueReference="93" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the wave speed (upstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="span[2].x_probe" valueReference="94" causality="parameter" variability="tunable" initial="exact" description="position of the movable displacement sensor, fraction of L">
      <Real unit="1" min="0" max="1" start="0.5"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="span[3].L" valueReference="95" causality="parameter" variability="fixed" initial="exact" description="free length of the span">
      <Real unit="m" min="0" start="0.33541019662496846"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="span[3].a0" valueReference="96" causality="parameter" variability="fixed" initial="exact" description="initial displacement amplitude a0*sin(a0_mode*pi*x/L)">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="span[3].a0_mode" valueReference="97" causality="parameter" variability="fixed" initial="exact" description="mode number of the initial displacement">
      <Integer min="1" start="1"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="span[3].b0" valueReference="98" causality="parameter" variability="fixed" initial="exact" description="initial velocity amplitude b0*exp(x/L)*sin(pi*x/L)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="span[3].g_v" valueReference="99" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the transport speed (downstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="span[3].g_c" valueReference="100" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the wave speed (downstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="span[3].g_v_up" valueReference="101" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the transport speed (upstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="span[3].g_c_up" valueReference="102" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the wave speed (upstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="span[3].x_probe" valueReference="103" causality="parameter" variability="tunable" initial="exact" description="position of the movable displacement sensor, fraction of L">
      <Real unit="1" min="0" max="1" start="0.5"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="span[4].L" valueReference="104" causality="parameter" variability="fixed" initial="exact" description="free length of the span">
      <Real unit="m" min="0" start="0.6641957542773064"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="span[4].a0" valueReference="105" causality="parameter" variability="fixed" initial="exact" description="initial displacement amplitude a0*sin(a0_mode*pi*x/L)">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="span[4].a0_mode" valueReference="106" causality="parameter" variability="fixed" initial="exact" description="mode number of the initial displacement">
      <Integer min="1" start="1"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="span[4].b0" valueReference="107" causality="parameter" variability="fixed" initial="exact" description="initial velocity amplitude b0*exp(x/L)*sin(pi*x/L)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="span[4].g_v" valueReference="108" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the transport speed (downstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="span[4].g_c" valueReference="109" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the wave speed (downstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="span[4].g_v_up" valueReference="110" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the transport speed (upstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="span[4].g_c_up" valueReference="111" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the wave speed (upstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="span[4].x_probe" valueReference="112" causality="parameter" variability="tunable" initial="exact" description="position of the movable displacement sensor, fraction of L">
      <Real unit="1" min="0" max="1" start="0.5"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="span[5].L" valueReference="113" causality="parameter" variability="fixed" initial="exact" description="free length of the span">
      <Real unit="m" min="0" start="0.8024437675002531"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="span[5].a0" valueReference="114" causality="parameter" variability="fixed" initial="exact" description="initial displacement amplitude a0*sin(a0_mode*pi*x/L)">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="span[5].a0_mode" valueReference="115" causality="parameter" variability="fixed" initial="exact" description="mode number of the initial displacement">
      <Integer min="1" start="1"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="span[5].b0" valueReference="116" causality="parameter" variability="fixed" initial="exact" description="initial velocity amplitude b0*exp(x/L)*sin(pi*x/L)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="span[5].g_v" valueReference="117" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the transport speed (downstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="span[5].g_c" valueReference="118" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the wave speed (downstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="span[5].g_v_up" valueReference="119" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the transport speed (upstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="span[5].g_c_up" valueReference="120" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the wave speed (upstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="span[5].x_probe" valueReference="121" causality="parameter" variability="tunable" initial="exact" description="position of the movable displacement sensor, fraction of L">
      <Real unit="1" min="0" max="1" start="0.5"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="unwinder.tau" valueReference="122" causality="input" variability="continuous" description="motor torque (control_mode = 0; ignored with control_mode = 1)">
      <Real unit="N.m" start="-4.5"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="pull1.tau" valueReference="123" causality="input" variability="continuous" description="motor torque (control_mode = 0; ignored with control_mode = 1)">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="pull2.tau" valueReference="124" causality="input" variability="continuous" description="motor torque (control_mode = 0; ignored with control_mode = 1)">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="rewinder.tau" valueReference="125" causality="input" variability="continuous" description="motor torque (control_mode = 0; ignored with control_mode = 1)">
      <Real unit="N.m" start="1.2"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="span[1].disturbance" valueReference="126" causality="input" variability="continuous" description="transverse displacement imposed at the span&apos;s upstream end">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="span[2].disturbance" valueReference="127" causality="input" variability="continuous" description="transverse displacement imposed at the span&apos;s upstream end">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="span[3].disturbance" valueReference="128" causality="input" variability="continuous" description="transverse displacement imposed at the span&apos;s upstream end">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="span[4].disturbance" valueReference="129" causality="input" variability="continuous" description="transverse displacement imposed at the span&apos;s upstream end">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="span[5].disturbance" valueReference="130" causality="input" variability="continuous" description="transverse displacement imposed at the span&apos;s upstream end">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="v_ref" valueReference="131" causality="input" variability="continuous" description="speed set-point (control_mode = 1) or prescribed speed (r2r_coupled = false)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="span[1].disturbance_rate" valueReference="132" causality="input" variability="continuous" description="rate of the disturbance, added to its input derivative (for Model Exchange, which has none)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="span[2].disturbance_rate" valueReference="133" causality="input" variability="continuous" description="rate of the disturbance, added to its input derivative (for Model Exchange, which has none)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="span[3].disturbance_rate" valueReference="134" causality="input" variability="continuous" description="rate of the disturbance, added to its input derivative (for Model Exchange, which has none)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="span[4].disturbance_rate" valueReference="135" causality="input" variability="continuous" description="rate of the disturbance, added to its input derivative (for Model Exchange, which has none)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="span[5].disturbance_rate" valueReference="136" causality="input" variability="continuous" description="rate of the disturbance, added to its input derivative (for Model Exchange, which has none)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="v_ref_rate" valueReference="137" causality="input" variability="continuous" description="rate of v_ref, added to its input derivative (for Model Exchange, which has none): the speed law&apos;s feed-forward and the prescribed acceleration">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="pull2.N_nip" valueReference="138" causality="input" variability="continuous" description="load of the nip roll pressing the web on this roll (&gt;= 0): adds 2*mu*N_nip to the traction limit (LINES.md §3)">
      <Real unit="N" min="0" start="0"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="span[1].T" valueReference="139" causality="output" variability="continuous" initial="calculated" description="transmitted tension">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="span[1].v" valueReference="140" causality="output" variability="continuous" initial="calculated" description="transport speed">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="span[1].v_star" valueReference="141" causality="output" variability="continuous" initial="calculated" description="dimensionless speed abs(v)/max(c, 1e-9 m/s); &gt;= 1 is supercritical">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="span[1].w_25" valueReference="142" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.25 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="span[1].w_50" valueReference="143" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.5 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="span[1].w_75" valueReference="144" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.75 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="span[1].w_probe" valueReference="145" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = x_probe*L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="span[1].w_50_rel" valueReference="146" causality="output" variability="continuous" initial="calculated" description="mid-span displacement relative to the chord between the contact points">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="span[1].E" valueReference="147" causality="output" variability="continuous" initial="calculated" description="vibration energy of the span">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="span[1].f1" valueReference="148" causality="output" variability="continuous" initial="calculated" description="first natural frequency at the current v, T (0 when slack or supercritical)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="span[1].slack" valueReference="149" causality="output" variability="discrete" initial="calculated" description="true while the span carries no tension">
      <Boolean/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="span[2].T" valueReference="150" causality="output" variability="continuous" initial="calculated" description="transmitted tension">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="span[2].v" valueReference="151" causality="output" variability="continuous" initial="calculated" description="transport speed">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="span[2].v_star" valueReference="152" causality="output" variability="continuous" initial="calculated" description="dimensionless speed abs(v)/max(c, 1e-9 m/s); &gt;= 1 is supercritical">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="span[2].w_25" valueReference="153" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.25 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="span[2].w_50" valueReference="154" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.5 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="span[2].w_75" valueReference="155" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.75 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="span[2].w_probe" valueReference="156" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = x_probe*L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="span[2].w_50_rel" valueReference="157" causality="output" variability="continuous" initial="calculated" description="mid-span displacement relative to the chord between the contact points">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="span[2].E" valueReference="158" causality="output" variability="continuous" initial="calculated" description="vibration energy of the span">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="span[2].f1" valueReference="159" causality="output" variability="continuous" initial="calculated" description="first natural frequency at the current v, T (0 when slack or supercritical)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="span[2].slack" valueReference="160" causality="output" variability="discrete" initial="calculated" description="true while the span carries no tension">
      <Boolean/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="span[3].T" valueReference="161" causality="output" variability="continuous" initial="calculated" description="transmitted tension">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="span[3].v" valueReference="162" causality="output" variability="continuous" initial="calculated" description="transport speed">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="span[3].v_star" valueReference="163" causality="output" variability="continuous" initial="calculated" description="dimensionless speed abs(v)/max(c, 1e-9 m/s); &gt;= 1 is supercritical">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="span[3].w_25" valueReference="164" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.25 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="span[3].w_50" valueReference="165" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.5 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="span[3].w_75" valueReference="166" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.75 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="span[3].w_probe" valueReference="167" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = x_probe*L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="span[3].w_50_rel" valueReference="168" causality="output" variability="continuous" initial="calculated" description="mid-span displacement relative to the chord between the contact points">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="span[3].E" valueReference="169" causality="output" variability="continuous" initial="calculated" description="vibration energy of the span">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="span[3].f1" valueReference="170" causality="output" variability="continuous" initial="calculated" description="first natural frequency at the current v, T (0 when slack or supercritical)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="span[3].slack" valueReference="171" causality="output" variability="discrete" initial="calculated" description="true while the span carries no tension">
      <Boolean/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="span[4].T" valueReference="172" causality="output" variability="continuous" initial="calculated" description="transmitted tension">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="span[4].v" valueReference="173" causality="output" variability="continuous" initial="calculated" description="transport speed">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="span[4].v_star" valueReference="174" causality="output" variability="continuous" initial="calculated" description="dimensionless speed abs(v)/max(c, 1e-9 m/s); &gt;= 1 is supercritical">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="span[4].w_25" valueReference="175" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.25 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="span[4].w_50" valueReference="176" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.5 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="span[4].w_75" valueReference="177" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.75 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="span[4].w_probe" valueReference="178" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = x_probe*L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="span[4].w_50_rel" valueReference="179" causality="output" variability="continuous" initial="calculated" description="mid-span displacement relative to the chord between the contact points">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="span[4].E" valueReference="180" causality="output" variability="continuous" initial="calculated" description="vibration energy of the span">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="span[4].f1" valueReference="181" causality="output" variability="continuous" initial="calculated" description="first natural frequency at the current v, T (0 when slack or supercritical)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="span[4].slack" valueReference="182" causality="output" variability="discrete" initial="calculated" description="true while the span carries no tension">
      <Boolean/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="span[5].T" valueReference="183" causality="output" variability="continuous" initial="calculated" description="transmitted tension">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="span[5].v" valueReference="184" causality="output" variability="continuous" initial="calculated" description="transport speed">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="span[5].v_star" valueReference="185" causality="output" variability="continuous" initial="calculated" description="dimensionless speed abs(v)/max(c, 1e-9 m/s); &gt;= 1 is supercritical">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="span[5].w_25" valueReference="186" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.25 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="span[5].w_50" valueReference="187" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.5 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="span[5].w_75" valueReference="188" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.75 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="span[5].w_probe" valueReference="189" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = x_probe*L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="span[5].w_50_rel" valueReference="190" causality="output" variability="continuous" initial="calculated" description="mid-span displacement relative to the chord between the contact points">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="span[5].E" valueReference="191" causality="output" variability="continuous" initial="calculated" description="vibration energy of the span">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="span[5].f1" valueReference="192" causality="output" variability="continuous" initial="calculated" description="first natural frequency at the current v, T (0 when slack or supercritical)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="span[5].slack" valueReference="193" causality="output" variability="discrete" initial="calculated" description="true while the span carries no tension">
      <Boolean/>
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="unwinder.omega" valueReference="194" causality="output" variability="continuous" initial="calculated" description="angular speed">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="unwinder.theta" valueReference="195" causality="output" variability="continuous" initial="calculated" description="angle turned since the start">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="unwinder.R" valueReference="196" causality="output" variability="continuous" initial="calculated" description="radius">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="unwinder.J" valueReference="197" causality="output" variability="continuous" initial="calculated" description="moment of inertia">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="unwinder.V" valueReference="198" causality="output" variability="continuous" initial="calculated" description="surface speed R*omega">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 199 -->
    <ScalarVariable name="unwinder.tau_motor" valueReference="199" causality="output" variability="continuous" initial="calculated" description="motor torque actually applied">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 200 -->
    <ScalarVariable name="idler1.omega" valueReference="200" causality="output" variability="continuous" initial="calculated" description="angular speed">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 201 -->
    <ScalarVariable name="idler1.theta" valueReference="201" causality="output" variability="continuous" initial="calculated" description="angle turned since the start">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 202 -->
    <ScalarVariable name="idler1.R" valueReference="202" causality="output" variability="continuous" initial="calculated" description="radius">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 203 -->
    <ScalarVariable name="idler1.J" valueReference="203" causality="output" variability="continuous" initial="calculated" description="moment of inertia">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 204 -->
    <ScalarVariable name="idler1.V" valueReference="204" causality="output" variability="continuous" initial="calculated" description="surface speed R*omega">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 205 -->
    <ScalarVariable name="pull1.omega" valueReference="205" causality="output" variability="continuous" initial="calculated" description="angular speed">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 206 -->
    <ScalarVariable name="pull1.theta" valueReference="206" causality="output" variability="continuous" initial="calculated" description="angle turned since the start">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 207 -->
    <ScalarVariable name="pull1.R" valueReference="207" causality="output" variability="continuous" initial="calculated" description="radius">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 208 -->
    <ScalarVariable name="pull1.J" valueReference="208" causality="output" variability="continuous" initial="calculated" description="moment of inertia">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 209 -->
    <ScalarVariable name="pull1.V" valueReference="209" causality="output" variability="continuous" initial="calculated" description="surface speed R*omega">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 210 -->
    <ScalarVariable name="pull1.tau_motor" valueReference="210" causality="output" variability="continuous" initial="calculated" description="motor torque actually applied">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 211 -->
    <ScalarVariable name="pull2.omega" valueReference="211" causality="output" variability="continuous" initial="calculated" description="angular speed">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 212 -->
    <ScalarVariable name="pull2.theta" valueReference="212" causality="output" variability="continuous" initial="calculated" description="angle turned since the start">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 213 -->
    <ScalarVariable name="pull2.R" valueReference="213" causality="output" variability="continuous" initial="calculated" description="radius">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 214 -->
    <ScalarVariable name="pull2.J" valueReference="214" causality="output" variability="continuous" initial="calculated" description="moment of inertia">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 215 -->
    <ScalarVariable name="pull2.V" valueReference="215" causality="output" variability="continuous" initial="calculated" description="surface speed R*omega">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 216 -->
    <ScalarVariable name="pull2.tau_motor" valueReference="216" causality="output" variability="continuous" initial="calculated" description="motor torque actually applied">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 217 -->
    <ScalarVariable name="idler2.omega" valueReference="217" causality="output" variability="continuous" initial="calculated" description="angular speed">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 218 -->
    <ScalarVariable name="idler2.theta" valueReference="218" causality="output" variability="continuous" initial="calculated" description="angle turned since the start">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 219 -->
    <ScalarVariable name="idler2.R" valueReference="219" causality="output" variability="continuous" initial="calculated" description="radius">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 220 -->
    <ScalarVariable name="idler2.J" valueReference="220" causality="output" variability="continuous" initial="calculated" description="moment of inertia">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 221 -->
    <ScalarVariable name="idler2.V" valueReference="221" causality="output" variability="continuous" initial="calculated" description="surface speed R*omega">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 222 -->
    <ScalarVariable name="rewinder.omega" valueReference="222" causality="output" variability="continuous" initial="calculated" description="angular speed">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 223 -->
    <ScalarVariable name="rewinder.theta" valueReference="223" causality="output" variability="continuous" initial="calculated" description="angle turned since the start">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 224 -->
    <ScalarVariable name="rewinder.R" valueReference="224" causality="output" variability="continuous" initial="calculated" description="radius">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 225 -->
    <ScalarVariable name="rewinder.J" valueReference="225" causality="output" variability="continuous" initial="calculated" description="moment of inertia">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 226 -->
    <ScalarVariable name="rewinder.V" valueReference="226" causality="output" variability="continuous" initial="calculated" description="surface speed R*omega">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 227 -->
    <ScalarVariable name="rewinder.tau_motor" valueReference="227" causality="output" variability="continuous" initial="calculated" description="motor torque actually applied">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 228 -->
    <ScalarVariable name="idler1.F_x" valueReference="228" causality="output" variability="continuous" initial="calculated" description="x component of the web&apos;s force on the roll">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 229 -->
    <ScalarVariable name="idler1.F_y" valueReference="229" causality="output" variability="continuous" initial="calculated" description="y component of the web&apos;s force on the roll">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 230 -->
    <ScalarVariable name="idler1.F_lc" valueReference="230" causality="output" variability="continuous" initial="calculated" description="the web&apos;s force along the load cell&apos;s axis (load_cell_angle), after its lag tau_lc">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 231 -->
    <ScalarVariable name="idler1.T_ind" valueReference="231" causality="output" variability="continuous" initial="calculated" description="the tension an indicator calibrated for equal tensions shows: F_lc/|(d_out - d_in).a|">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 232 -->
    <ScalarVariable name="idler2.F_x" valueReference="232" causality="output" variability="continuous" initial="calculated" description="x component of the web&apos;s force on the roll">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 233 -->
    <ScalarVariable name="idler2.F_y" valueReference="233" causality="output" variability="continuous" initial="calculated" description="y component of the web&apos;s force on the roll">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 234 -->
    <ScalarVariable name="idler2.F_lc" valueReference="234" causality="output" variability="continuous" initial="calculated" description="the web&apos;s force along the load cell&apos;s axis (load_cell_angle), after its lag tau_lc">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 235 -->
    <ScalarVariable name="idler2.T_ind" valueReference="235" causality="output" variability="continuous" initial="calculated" description="the tension an indicator calibrated for equal tensions shows: F_lc/|(d_out - d_in).a|">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 236 -->
    <ScalarVariable name="pull1.V_web" valueReference="236" causality="output" variability="continuous" initial="calculated" description="the web&apos;s speed over the roll: its surface speed R*omega while the web sticks">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 237 -->
    <ScalarVariable name="pull1.slip" valueReference="237" causality="output" variability="discrete" initial="calculated" description="0 the web sticks, +1 it slips with the roll faster than the web, -1 slower (a braked idler)">
      <Integer min="-1" max="1"/>
    </ScalarVariable>
    <!-- 238 -->
    <ScalarVariable name="pull1.mu_eff" valueReference="238" causality="output" variability="continuous" initial="calculated" description="the friction coefficient in use: mu sticking, mu_k slipping, scaled by the air film where air entrainment is on">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 239 -->
    <ScalarVariable name="pull1.h_air" valueReference="239" causality="output" variability="continuous" initial="calculated" description="thickness of the entrained air film 0.643*R*(6*eta_air*U/T_w)^(2/3) (Knox and Sweeney)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 240 -->
    <ScalarVariable name="pull2.V_web" valueReference="240" causality="output" variability="continuous" initial="calculated" description="the web&apos;s speed over the roll: its surface speed R*omega while the web sticks">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 241 -->
    <ScalarVariable name="pull2.slip" valueReference="241" causality="output" variability="discrete" initial="calculated" description="0 the web sticks, +1 it slips with the roll faster than the web, -1 slower (a braked idler)">
      <Integer min="-1" max="1"/>
    </ScalarVariable>
    <!-- 242 -->
    <ScalarVariable name="pull2.mu_eff" valueReference="242" causality="output" variability="continuous" initial="calculated" description="the friction coefficient in use: mu sticking, mu_k slipping, scaled by the air film where air entrainment is on">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 243 -->
    <ScalarVariable name="pull2.h_air" valueReference="243" causality="output" variability="continuous" initial="calculated" description="thickness of the entrained air film 0.643*R*(6*eta_air*U/T_w)^(2/3) (Knox and Sweeney)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 244 -->
    <ScalarVariable name="state.unwinder.theta" valueReference="244" causality="local" variability="continuous" initial="calculated" description="angle of roll unwinder (MODEL.md §4)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 245 -->
    <ScalarVariable name="state.unwinder.Omega" valueReference="245" causality="local" variability="continuous" initial="calculated" description="angular speed of roll unwinder (MODEL.md §4)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 246 -->
    <ScalarVariable name="state.idler1.theta" valueReference="246" causality="local" variability="continuous" initial="calculated" description="angle of roll idler1 (MODEL.md §4)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 247 -->
    <ScalarVariable name="state.idler1.Omega" valueReference="247" causality="local" variability="continuous" initial="calculated" description="angular speed of roll idler1 (MODEL.md §4)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 248 -->
    <ScalarVariable name="state.pull1.theta" valueReference="248" causality="local" variability="continuous" initial="calculated" description="angle of roll pull1 (MODEL.md §4)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 249 -->
    <ScalarVariable name="state.pull1.Omega" valueReference="249" causality="local" variability="continuous" initial="calculated" description="angular speed of roll pull1 (MODEL.md §4)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 250 -->
    <ScalarVariable name="state.pull2.theta" valueReference="250" causality="local" variability="continuous" initial="calculated" description="angle of roll pull2 (MODEL.md §4)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 251 -->
    <ScalarVariable name="state.pull2.Omega" valueReference="251" causality="local" variability="continuous" initial="calculated" description="angular speed of roll pull2 (MODEL.md §4)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 252 -->
    <ScalarVariable name="state.idler2.theta" valueReference="252" causality="local" variability="continuous" initial="calculated" description="angle of roll idler2 (MODEL.md §4)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 253 -->
    <ScalarVariable name="state.idler2.Omega" valueReference="253" causality="local" variability="continuous" initial="calculated" description="angular speed of roll idler2 (MODEL.md §4)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 254 -->
    <ScalarVariable name="state.rewinder.theta" valueReference="254" causality="local" variability="continuous" initial="calculated" description="angle of roll rewinder (MODEL.md §4)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 255 -->
    <ScalarVariable name="state.rewinder.Omega" valueReference="255" causality="local" variability="continuous" initial="calculated" description="angular speed of roll rewinder (MODEL.md §4)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 256 -->
    <ScalarVariable name="state.span[1].T_elastic" valueReference="256" causality="local" variability="continuous" initial="calculated" description="elastic tension of span[1] (MODEL.md §4)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 257 -->
    <ScalarVariable name="state.span[2].T_elastic" valueReference="257" causality="local" variability="continuous" initial="calculated" description="elastic tension of span[2] (MODEL.md §4)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 258 -->
    <ScalarVariable name="state.span[3].T_elastic" valueReference="258" causality="local" variability="continuous" initial="calculated" description="elastic tension of span[3] (MODEL.md §4)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 259 -->
    <ScalarVariable name="state.span[4].T_elastic" valueReference="259" causality="local" variability="continuous" initial="calculated" description="elastic tension of span[4] (MODEL.md §4)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 260 -->
    <ScalarVariable name="state.span[5].T_elastic" valueReference="260" causality="local" variability="continuous" initial="calculated" description="elastic tension of span[5] (MODEL.md §4)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 261 -->
    <ScalarVariable name="state.span[1].w[1]" valueReference="261" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 1">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 262 -->
    <ScalarVariable name="state.span[1].w[2]" valueReference="262" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 2">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 263 -->
    <ScalarVariable name="state.span[1].w[3]" valueReference="263" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 3">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 264 -->
    <ScalarVariable name="state.span[1].w[4]" valueReference="264" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 4">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 265 -->
    <ScalarVariable name="state.span[1].w[5]" valueReference="265" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 5">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 266 -->
    <ScalarVariable name="state.span[1].w[6]" valueReference="266" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 6">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 267 -->
    <ScalarVariable name="state.span[1].w[7]" valueReference="267" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 7">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 268 -->
    <ScalarVariable name="state.span[1].w[8]" valueReference="268" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 8">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 269 -->
    <ScalarVariable name="state.span[1].w[9]" valueReference="269" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 9">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 270 -->
    <ScalarVariable name="state.span[1].w[10]" valueReference="270" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 10">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 271 -->
    <ScalarVariable name="state.span[1].w[11]" valueReference="271" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 11">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 272 -->
    <ScalarVariable name="state.span[1].w[12]" valueReference="272" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 12">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 273 -->
    <ScalarVariable name="state.span[1].w[13]" valueReference="273" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 13">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 274 -->
    <ScalarVariable name="state.span[1].w[14]" valueReference="274" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 14">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 275 -->
    <ScalarVariable name="state.span[1].w[15]" valueReference="275" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 15">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 276 -->
    <ScalarVariable name="state.span[1].w[16]" valueReference="276" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 16">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 277 -->
    <ScalarVariable name="state.span[1].w[17]" valueReference="277" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 17">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 278 -->
    <ScalarVariable name="state.span[1].w[18]" valueReference="278" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 18">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 279 -->
    <ScalarVariable name="state.span[1].w[19]" valueReference="279" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 19">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 280 -->
    <ScalarVariable name="state.span[1].w[20]" valueReference="280" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 20">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 281 -->
    <ScalarVariable name="state.span[1].w[21]" valueReference="281" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 21">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 282 -->
    <ScalarVariable name="state.span[1].w[22]" valueReference="282" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 22">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 283 -->
    <ScalarVariable name="state.span[1].w[23]" valueReference="283" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 23">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 284 -->
    <ScalarVariable name="state.span[1].w[24]" valueReference="284" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 24">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 285 -->
    <ScalarVariable name="state.span[1].w[25]" valueReference="285" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 25">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 286 -->
    <ScalarVariable name="state.span[1].w[26]" valueReference="286" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 26">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 287 -->
    <ScalarVariable name="state.span[1].w[27]" valueReference="287" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 27">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 288 -->
    <ScalarVariable name="state.span[1].w[28]" valueReference="288" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 28">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 289 -->
    <ScalarVariable name="state.span[1].w[29]" valueReference="289" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 29">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 290 -->
    <ScalarVariable name="state.span[1].w[30]" valueReference="290" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 30">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 291 -->
    <ScalarVariable name="state.span[1].w[31]" valueReference="291" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 31">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 292 -->
    <ScalarVariable name="state.span[1].w[32]" valueReference="292" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 32">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 293 -->
    <ScalarVariable name="state.span[1].w[33]" valueReference="293" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 33">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 294 -->
    <ScalarVariable name="state.span[1].w[34]" valueReference="294" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 34">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 295 -->
    <ScalarVariable name="state.span[1].w[35]" valueReference="295" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 35">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 296 -->
    <ScalarVariable name="state.span[1].w[36]" valueReference="296" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 36">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 297 -->
    <ScalarVariable name="state.span[1].w[37]" valueReference="297" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 37">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 298 -->
    <ScalarVariable name="state.span[1].w[38]" valueReference="298" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 38">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 299 -->
    <ScalarVariable name="state.span[1].w[39]" valueReference="299" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 39">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 300 -->
    <ScalarVariable name="state.span[1].w[40]" valueReference="300" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 40">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 301 -->
    <ScalarVariable name="state.span[1].w[41]" valueReference="301" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 41">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 302 -->
    <ScalarVariable name="state.span[1].w[42]" valueReference="302" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 42">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 303 -->
    <ScalarVariable name="state.span[1].w[43]" valueReference="303" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 43">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 304 -->
    <ScalarVariable name="state.span[1].w[44]" valueReference="304" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 44">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 305 -->
    <ScalarVariable name="state.span[1].w[45]" valueReference="305" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 45">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 306 -->
    <ScalarVariable name="state.span[1].w[46]" valueReference="306" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 46">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 307 -->
    <ScalarVariable name="state.span[1].w[47]" valueReference="307" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 47">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 308 -->
    <ScalarVariable name="state.span[1].w[48]" valueReference="308" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 48">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 309 -->
    <ScalarVariable name="state.span[1].w[49]" valueReference="309" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 49">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 310 -->
    <ScalarVariable name="state.span[1].wdot[1]" valueReference="310" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 1">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 311 -->
    <ScalarVariable name="state.span[1].wdot[2]" valueReference="311" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 2">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 312 -->
    <ScalarVariable name="state.span[1].wdot[3]" valueReference="312" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 3">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 313 -->
    <ScalarVariable name="state.span[1].wdot[4]" valueReference="313" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 4">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 314 -->
    <ScalarVariable name="state.span[1].wdot[5]" valueReference="314" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 5">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 315 -->
    <ScalarVariable name="state.span[1].wdot[6]" valueReference="315" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 6">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 316 -->
    <ScalarVariable name="state.span[1].wdot[7]" valueReference="316" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 7">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 317 -->
    <ScalarVariable name="state.span[1].wdot[8]" valueReference="317" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 8">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 318 -->
    <ScalarVariable name="state.span[1].wdot[9]" valueReference="318" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 9">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 319 -->
    <ScalarVariable name="state.span[1].wdot[10]" valueReference="319" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 10">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 320 -->
    <ScalarVariable name="state.span[1].wdot[11]" valueReference="320" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 11">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 321 -->
    <ScalarVariable name="state.span[1].wdot[12]" valueReference="321" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 12">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 322 -->
    <ScalarVariable name="state.span[1].wdot[13]" valueReference="322" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 13">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 323 -->
    <ScalarVariable name="state.span[1].wdot[14]" valueReference="323" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 14">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 324 -->
    <ScalarVariable name="state.span[1].wdot[15]" valueReference="324" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 15">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 325 -->
    <ScalarVariable name="state.span[1].wdot[16]" valueReference="325" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 16">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 326 -->
    <ScalarVariable name="state.span[1].wdot[17]" valueReference="326" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 17">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 327 -->
    <ScalarVariable name="state.span[1].wdot[18]" valueReference="327" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 18">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 328 -->
    <ScalarVariable name="state.span[1].wdot[19]" valueReference="328" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 19">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 329 -->
    <ScalarVariable name="state.span[1].wdot[20]" valueReference="329" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 20">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 330 -->
    <ScalarVariable name="state.span[1].wdot[21]" valueReference="330" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 21">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 331 -->
    <ScalarVariable name="state.span[1].wdot[22]" valueReference="331" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 22">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 332 -->
    <ScalarVariable name="state.span[1].wdot[23]" valueReference="332" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 23">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 333 -->
    <ScalarVariable name="state.span[1].wdot[24]" valueReference="333" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 24">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 334 -->
    <ScalarVariable name="state.span[1].wdot[25]" valueReference="334" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 25">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 335 -->
    <ScalarVariable name="state.span[1].wdot[26]" valueReference="335" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 26">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 336 -->
    <ScalarVariable name="state.span[1].wdot[27]" valueReference="336" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 27">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 337 -->
    <ScalarVariable name="state.span[1].wdot[28]" valueReference="337" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 28">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 338 -->
    <ScalarVariable name="state.span[1].wdot[29]" valueReference="338" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 29">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 339 -->
    <ScalarVariable name="state.span[1].wdot[30]" valueReference="339" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 30">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 340 -->
    <ScalarVariable name="state.span[1].wdot[31]" valueReference="340" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 31">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 341 -->
    <ScalarVariable name="state.span[1].wdot[32]" valueReference="341" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 32">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 342 -->
    <ScalarVariable name="state.span[1].wdot[33]" valueReference="342" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 33">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 343 -->
    <ScalarVariable name="state.span[1].wdot[34]" valueReference="343" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 34">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 344 -->
    <ScalarVariable name="state.span[1].wdot[35]" valueReference="344" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 35">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 345 -->
    <ScalarVariable name="state.span[1].wdot[36]" valueReference="345" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 36">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 346 -->
    <ScalarVariable name="state.span[1].wdot[37]" valueReference="346" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 37">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 347 -->
    <ScalarVariable name="state.span[1].wdot[38]" valueReference="347" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 38">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 348 -->
    <ScalarVariable name="state.span[1].wdot[39]" valueReference="348" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 39">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 349 -->
    <ScalarVariable name="state.span[1].wdot[40]" valueReference="349" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 40">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 350 -->
    <ScalarVariable name="state.span[1].wdot[41]" valueReference="350" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 41">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 351 -->
    <ScalarVariable name="state.span[1].wdot[42]" valueReference="351" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 42">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 352 -->
    <ScalarVariable name="state.span[1].wdot[43]" valueReference="352" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 43">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 353 -->
    <ScalarVariable name="state.span[1].wdot[44]" valueReference="353" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 44">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 354 -->
    <ScalarVariable name="state.span[1].wdot[45]" valueReference="354" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 45">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 355 -->
    <ScalarVariable name="state.span[1].wdot[46]" valueReference="355" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 46">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 356 -->
    <ScalarVariable name="state.span[1].wdot[47]" valueReference="356" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 47">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 357 -->
    <ScalarVariable name="state.span[1].wdot[48]" valueReference="357" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 48">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 358 -->
    <ScalarVariable name="state.span[1].wdot[49]" valueReference="358" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 49">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 359 -->
    <ScalarVariable name="state.span[2].w[1]" valueReference="359" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 1">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 360 -->
    <ScalarVariable name="state.span[2].w[2]" valueReference="360" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 2">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 361 -->
    <ScalarVariable name="state.span[2].w[3]" valueReference="361" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 3">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 362 -->
    <ScalarVariable name="state.span[2].w[4]" valueReference="362" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 4">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 363 -->
    <ScalarVariable name="state.span[2].w[5]" valueReference="363" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 5">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 364 -->
    <ScalarVariable name="state.span[2].w[6]" valueReference="364" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 6">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 365 -->
    <ScalarVariable name="state.span[2].w[7]" valueReference="365" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 7">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 366 -->
    <ScalarVariable name="state.span[2].w[8]" valueReference="366" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 8">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 367 -->
    <ScalarVariable name="state.span[2].w[9]" valueReference="367" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 9">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 368 -->
    <ScalarVariable name="state.span[2].w[10]" valueReference="368" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 10">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 369 -->
    <ScalarVariable name="state.span[2].w[11]" valueReference="369" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 11">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 370 -->
    <ScalarVariable name="state.span[2].w[12]" valueReference="370" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 12">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 371 -->
    <ScalarVariable name="state.span[2].w[13]" valueReference="371" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 13">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 372 -->
    <ScalarVariable name="state.span[2].w[14]" valueReference="372" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 14">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 373 -->
    <ScalarVariable name="state.span[2].w[15]" valueReference="373" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 15">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 374 -->
    <ScalarVariable name="state.span[2].w[16]" valueReference="374" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 16">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 375 -->
    <ScalarVariable name="state.span[2].w[17]" valueReference="375" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 17">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 376 -->
    <ScalarVariable name="state.span[2].w[18]" valueReference="376" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 18">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 377 -->
    <ScalarVariable name="state.span[2].w[19]" valueReference="377" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 19">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 378 -->
    <ScalarVariable name="state.span[2].w[20]" valueReference="378" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 20">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 379 -->
    <ScalarVariable name="state.span[2].w[21]" valueReference="379" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 21">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 380 -->
    <ScalarVariable name="state.span[2].w[22]" valueReference="380" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 22">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 381 -->
    <ScalarVariable name="state.span[2].w[23]" valueReference="381" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 23">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 382 -->
    <ScalarVariable name="state.span[2].w[24]" valueReference="382" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 24">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 383 -->
    <ScalarVariable name="state.span[2].w[25]" valueReference="383" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 25">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 384 -->
    <ScalarVariable name="state.span[2].w[26]" valueReference="384" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 26">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 385 -->
    <ScalarVariable name="state.span[2].w[27]" valueReference="385" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 27">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 386 -->
    <ScalarVariable name="state.span[2].w[28]" valueReference="386" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 28">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 387 -->
    <ScalarVariable name="state.span[2].w[29]" valueReference="387" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 29">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 388 -->
    <ScalarVariable name="state.span[2].w[30]" valueReference="388" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 30">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 389 -->
    <ScalarVariable name="state.span[2].w[31]" valueReference="389" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 31">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 390 -->
    <ScalarVariable name="state.span[2].w[32]" valueReference="390" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 32">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 391 -->
    <ScalarVariable name="state.span[2].w[33]" valueReference="391" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 33">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 392 -->
    <ScalarVariable name="state.span[2].w[34]" valueReference="392" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 34">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 393 -->
    <ScalarVariable name="state.span[2].w[35]" valueReference="393" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 35">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 394 -->
    <ScalarVariable name="state.span[2].w[36]" valueReference="394" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 36">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 395 -->
    <ScalarVariable name="state.span[2].w[37]" valueReference="395" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 37">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 396 -->
    <ScalarVariable name="state.span[2].w[38]" valueReference="396" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 38">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 397 -->
    <ScalarVariable name="state.span[2].w[39]" valueReference="397" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 39">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 398 -->
    <ScalarVariable name="state.span[2].w[40]" valueReference="398" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 40">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 399 -->
    <ScalarVariable name="state.span[2].w[41]" valueReference="399" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 41">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 400 -->
    <ScalarVariable name="state.span[2].w[42]" valueReference="400" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 42">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 401 -->
    <ScalarVariable name="state.span[2].w[43]" valueReference="401" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 43">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 402 -->
    <ScalarVariable name="state.span[2].w[44]" valueReference="402" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 44">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 403 -->
    <ScalarVariable name="state.span[2].w[45]" valueReference="403" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 45">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 404 -->
    <ScalarVariable name="state.span[2].w[46]" valueReference="404" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 46">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 405 -->
    <ScalarVariable name="state.span[2].w[47]" valueReference="405" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 47">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 406 -->
    <ScalarVariable name="state.span[2].w[48]" valueReference="406" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 48">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 407 -->
    <ScalarVariable name="state.span[2].w[49]" valueReference="407" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 49">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 408 -->
    <ScalarVariable name="state.span[2].wdot[1]" valueReference="408" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 1">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 409 -->
    <ScalarVariable name="state.span[2].wdot[2]" valueReference="409" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 2">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 410 -->
    <ScalarVariable name="state.span[2].wdot[3]" valueReference="410" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 3">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 411 -->
    <ScalarVariable name="state.span[2].wdot[4]" valueReference="411" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 4">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 412 -->
    <ScalarVariable name="state.span[2].wdot[5]" valueReference="412" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 5">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 413 -->
    <ScalarVariable name="state.span[2].wdot[6]" valueReference="413" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 6">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 414 -->
    <ScalarVariable name="state.span[2].wdot[7]" valueReference="414" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 7">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 415 -->
    <ScalarVariable name="state.span[2].wdot[8]" valueReference="415" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 8">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 416 -->
    <ScalarVariable name="state.span[2].wdot[9]" valueReference="416" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 9">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 417 -->
    <ScalarVariable name="state.span[2].wdot[10]" valueReference="417" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 10">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 418 -->
    <ScalarVariable name="state.span[2].wdot[11]" valueReference="418" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 11">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 419 -->
    <ScalarVariable name="state.span[2].wdot[12]" valueReference="419" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 12">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 420 -->
    <ScalarVariable name="state.span[2].wdot[13]" valueReference="420" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 13">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 421 -->
    <ScalarVariable name="state.span[2].wdot[14]" valueReference="421" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 14">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 422 -->
    <ScalarVariable name="state.span[2].wdot[15]" valueReference="422" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 15">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 423 -->
    <ScalarVariable name="state.span[2].wdot[16]" valueReference="423" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 16">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 424 -->
    <ScalarVariable name="state.span[2].wdot[17]" valueReference="424" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 17">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 425 -->
    <ScalarVariable name="state.span[2].wdot[18]" valueReference="425" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 18">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 426 -->
    <ScalarVariable name="state.span[2].wdot[19]" valueReference="426" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 19">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 427 -->
    <ScalarVariable name="state.span[2].wdot[20]" valueReference="427" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 20">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 428 -->
    <ScalarVariable name="state.span[2].wdot[21]" valueReference="428" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 21">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 429 -->
    <ScalarVariable name="state.span[2].wdot[22]" valueReference="429" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 22">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 430 -->
    <ScalarVariable name="state.span[2].wdot[23]" valueReference="430" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 23">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 431 -->
    <ScalarVariable name="state.span[2].wdot[24]" valueReference="431" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 24">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 432 -->
    <ScalarVariable name="state.span[2].wdot[25]" valueReference="432" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 25">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 433 -->
    <ScalarVariable name="state.span[2].wdot[26]" valueReference="433" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 26">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 434 -->
    <ScalarVariable name="state.span[2].wdot[27]" valueReference="434" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 27">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 435 -->
    <ScalarVariable name="state.span[2].wdot[28]" valueReference="435" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 28">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 436 -->
    <ScalarVariable name="state.span[2].wdot[29]" valueReference="436" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 29">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 437 -->
    <ScalarVariable name="state.span[2].wdot[30]" valueReference="437" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 30">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 438 -->
    <ScalarVariable name="state.span[2].wdot[31]" valueReference="438" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 31">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 439 -->
    <ScalarVariable name="state.span[2].wdot[32]" valueReference="439" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 32">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 440 -->
    <ScalarVariable name="state.span[2].wdot[33]" valueReference="440" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 33">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 441 -->
    <ScalarVariable name="state.span[2].wdot[34]" valueReference="441" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 34">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 442 -->
    <ScalarVariable name="state.span[2].wdot[35]" valueReference="442" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 35">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 443 -->
    <ScalarVariable name="state.span[2].wdot[36]" valueReference="443" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 36">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 444 -->
    <ScalarVariable name="state.span[2].wdot[37]" valueReference="444" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 37">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 445 -->
    <ScalarVariable name="state.span[2].wdot[38]" valueReference="445" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 38">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 446 -->
    <ScalarVariable name="state.span[2].wdot[39]" valueReference="446" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 39">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 447 -->
    <ScalarVariable name="state.span[2].wdot[40]" valueReference="447" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 40">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 448 -->
    <ScalarVariable name="state.span[2].wdot[41]" valueReference="448" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 41">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 449 -->
    <ScalarVariable name="state.span[2].wdot[42]" valueReference="449" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 42">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 450 -->
    <ScalarVariable name="state.span[2].wdot[43]" valueReference="450" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 43">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 451 -->
    <ScalarVariable name="state.span[2].wdot[44]" valueReference="451" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 44">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 452 -->
    <ScalarVariable name="state.span[2].wdot[45]" valueReference="452" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 45">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 453 -->
    <ScalarVariable name="state.span[2].wdot[46]" valueReference="453" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 46">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 454 -->
    <ScalarVariable name="state.span[2].wdot[47]" valueReference="454" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 47">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 455 -->
    <ScalarVariable name="state.span[2].wdot[48]" valueReference="455" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 48">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 456 -->
    <ScalarVariable name="state.span[2].wdot[49]" valueReference="456" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 49">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 457 -->
    <ScalarVariable name="state.span[3].w[1]" valueReference="457" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 1">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 458 -->
    <ScalarVariable name="state.span[3].w[2]" valueReference="458" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 2">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 459 -->
    <ScalarVariable name="state.span[3].w[3]" valueReference="459" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 3">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 460 -->
    <ScalarVariable name="state.span[3].w[4]" valueReference="460" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 4">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 461 -->
    <ScalarVariable name="state.span[3].w[5]" valueReference="461" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 5">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 462 -->
    <ScalarVariable name="state.span[3].w[6]" valueReference="462" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 6">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 463 -->
    <ScalarVariable name="state.span[3].w[7]" valueReference="463" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 7">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 464 -->
    <ScalarVariable name="state.span[3].w[8]" valueReference="464" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 8">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 465 -->
    <ScalarVariable name="state.span[3].w[9]" valueReference="465" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 9">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 466 -->
    <ScalarVariable name="state.span[3].w[10]" valueReference="466" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 10">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 467 -->
    <ScalarVariable name="state.span[3].w[11]" valueReference="467" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 11">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 468 -->
    <ScalarVariable name="state.span[3].w[12]" valueReference="468" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 12">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 469 -->
    <ScalarVariable name="state.span[3].w[13]" valueReference="469" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 13">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 470 -->
    <ScalarVariable name="state.span[3].w[14]" valueReference="470" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 14">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 471 -->
    <ScalarVariable name="state.span[3].w[15]" valueReference="471" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 15">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 472 -->
    <ScalarVariable name="state.span[3].w[16]" valueReference="472" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 16">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 473 -->
    <ScalarVariable name="state.span[3].w[17]" valueReference="473" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 17">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 474 -->
    <ScalarVariable name="state.span[3].w[18]" valueReference="474" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 18">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 475 -->
    <ScalarVariable name="state.span[3].w[19]" valueReference="475" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 19">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 476 -->
    <ScalarVariable name="state.span[3].w[20]" valueReference="476" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 20">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 477 -->
    <ScalarVariable name="state.span[3].w[21]" valueReference="477" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 21">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 478 -->
    <ScalarVariable name="state.span[3].w[22]" valueReference="478" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 22">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 479 -->
    <ScalarVariable name="state.span[3].w[23]" valueReference="479" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 23">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 480 -->
    <ScalarVariable name="state.span[3].w[24]" valueReference="480" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 24">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 481 -->
    <ScalarVariable name="state.span[3].w[25]" valueReference="481" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 25">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 482 -->
    <ScalarVariable name="state.span[3].w[26]" valueReference="482" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 26">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 483 -->
    <ScalarVariable name="state.span[3].w[27]" valueReference="483" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 27">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 484 -->
    <ScalarVariable name="state.span[3].w[28]" valueReference="484" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 28">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 485 -->
    <ScalarVariable name="state.span[3].w[29]" valueReference="485" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 29">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 486 -->
    <ScalarVariable name="state.span[3].w[30]" valueReference="486" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 30">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 487 -->
    <ScalarVariable name="state.span[3].w[31]" valueReference="487" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 31">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 488 -->
    <ScalarVariable name="state.span[3].w[32]" valueReference="488" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 32">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 489 -->
    <ScalarVariable name="state.span[3].w[33]" valueReference="489" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 33">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 490 -->
    <ScalarVariable name="state.span[3].w[34]" valueReference="490" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 34">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 491 -->
    <ScalarVariable name="state.span[3].w[35]" valueReference="491" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 35">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 492 -->
    <ScalarVariable name="state.span[3].w[36]" valueReference="492" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 36">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 493 -->
    <ScalarVariable name="state.span[3].w[37]" valueReference="493" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 37">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 494 -->
    <ScalarVariable name="state.span[3].w[38]" valueReference="494" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 38">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 495 -->
    <ScalarVariable name="state.span[3].w[39]" valueReference="495" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 39">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 496 -->
    <ScalarVariable name="state.span[3].w[40]" valueReference="496" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 40">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 497 -->
    <ScalarVariable name="state.span[3].w[41]" valueReference="497" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 41">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 498 -->
    <ScalarVariable name="state.span[3].w[42]" valueReference="498" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 42">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 499 -->
    <ScalarVariable name="state.span[3].w[43]" valueReference="499" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 43">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 500 -->
    <ScalarVariable name="state.span[3].w[44]" valueReference="500" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 44">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 501 -->
    <ScalarVariable name="state.span[3].w[45]" valueReference="501" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 45">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 502 -->
    <ScalarVariable name="state.span[3].w[46]" valueReference="502" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 46">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 503 -->
    <ScalarVariable name="state.span[3].w[47]" valueReference="503" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 47">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 504 -->
    <ScalarVariable name="state.span[3].w[48]" valueReference="504" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 48">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 505 -->
    <ScalarVariable name="state.span[3].w[49]" valueReference="505" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 49">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 506 -->
    <ScalarVariable name="state.span[3].wdot[1]" valueReference="506" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 1">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 507 -->
    <ScalarVariable name="state.span[3].wdot[2]" valueReference="507" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 2">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 508 -->
    <ScalarVariable name="state.span[3].wdot[3]" valueReference="508" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 3">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 509 -->
    <ScalarVariable name="state.span[3].wdot[4]" valueReference="509" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 4">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 510 -->
    <ScalarVariable name="state.span[3].wdot[5]" valueReference="510" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 5">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 511 -->
    <ScalarVariable name="state.span[3].wdot[6]" valueReference="511" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 6">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 512 -->
    <ScalarVariable name="state.span[3].wdot[7]" valueReference="512" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 7">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 513 -->
    <ScalarVariable name="state.span[3].wdot[8]" valueReference="513" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 8">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 514 -->
    <ScalarVariable name="state.span[3].wdot[9]" valueReference="514" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 9">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 515 -->
    <ScalarVariable name="state.span[3].wdot[10]" valueReference="515" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 10">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 516 -->
    <ScalarVariable name="state.span[3].wdot[11]" valueReference="516" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 11">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 517 -->
    <ScalarVariable name="state.span[3].wdot[12]" valueReference="517" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 12">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 518 -->
    <ScalarVariable name="state.span[3].wdot[13]" valueReference="518" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 13">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 519 -->
    <ScalarVariable name="state.span[3].wdot[14]" valueReference="519" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 14">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 520 -->
    <ScalarVariable name="state.span[3].wdot[15]" valueReference="520" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 15">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 521 -->
    <ScalarVariable name="state.span[3].wdot[16]" valueReference="521" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 16">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 522 -->
    <ScalarVariable name="state.span[3].wdot[17]" valueReference="522" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 17">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 523 -->
    <ScalarVariable name="state.span[3].wdot[18]" valueReference="523" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 18">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 524 -->
    <ScalarVariable name="state.span[3].wdot[19]" valueReference="524" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 19">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 525 -->
    <ScalarVariable name="state.span[3].wdot[20]" valueReference="525" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 20">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 526 -->
    <ScalarVariable name="state.span[3].wdot[21]" valueReference="526" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 21">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 527 -->
    <ScalarVariable name="state.span[3].wdot[22]" valueReference="527" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 22">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 528 -->
    <ScalarVariable name="state.span[3].wdot[23]" valueReference="528" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 23">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 529 -->
    <ScalarVariable name="state.span[3].wdot[24]" valueReference="529" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 24">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 530 -->
    <ScalarVariable name="state.span[3].wdot[25]" valueReference="530" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 25">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 531 -->
    <ScalarVariable name="state.span[3].wdot[26]" valueReference="531" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 26">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 532 -->
    <ScalarVariable name="state.span[3].wdot[27]" valueReference="532" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 27">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 533 -->
    <ScalarVariable name="state.span[3].wdot[28]" valueReference="533" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 28">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 534 -->
    <ScalarVariable name="state.span[3].wdot[29]" valueReference="534" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 29">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 535 -->
    <ScalarVariable name="state.span[3].wdot[30]" valueReference="535" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 30">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 536 -->
    <ScalarVariable name="state.span[3].wdot[31]" valueReference="536" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 31">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 537 -->
    <ScalarVariable name="state.span[3].wdot[32]" valueReference="537" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 32">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 538 -->
    <ScalarVariable name="state.span[3].wdot[33]" valueReference="538" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 33">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 539 -->
    <ScalarVariable name="state.span[3].wdot[34]" valueReference="539" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 34">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 540 -->
    <ScalarVariable name="state.span[3].wdot[35]" valueReference="540" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 35">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 541 -->
    <ScalarVariable name="state.span[3].wdot[36]" valueReference="541" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 36">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 542 -->
    <ScalarVariable name="state.span[3].wdot[37]" valueReference="542" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 37">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 543 -->
    <ScalarVariable name="state.span[3].wdot[38]" valueReference="543" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 38">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 544 -->
    <ScalarVariable name="state.span[3].wdot[39]" valueReference="544" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 39">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 545 -->
    <ScalarVariable name="state.span[3].wdot[40]" valueReference="545" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 40">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 546 -->
    <ScalarVariable name="state.span[3].wdot[41]" valueReference="546" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 41">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 547 -->
    <ScalarVariable name="state.span[3].wdot[42]" valueReference="547" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 42">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 548 -->
    <ScalarVariable name="state.span[3].wdot[43]" valueReference="548" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 43">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 549 -->
    <ScalarVariable name="state.span[3].wdot[44]" valueReference="549" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 44">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 550 -->
    <ScalarVariable name="state.span[3].wdot[45]" valueReference="550" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 45">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 551 -->
    <ScalarVariable name="state.span[3].wdot[46]" valueReference="551" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 46">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 552 -->
    <ScalarVariable name="state.span[3].wdot[47]" valueReference="552" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 47">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 553 -->
    <ScalarVariable name="state.span[3].wdot[48]" valueReference="553" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 48">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 554 -->
    <ScalarVariable name="state.span[3].wdot[49]" valueReference="554" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 49">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 555 -->
    <ScalarVariable name="state.span[4].w[1]" valueReference="555" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 1">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 556 -->
    <ScalarVariable name="state.span[4].w[2]" valueReference="556" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 2">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 557 -->
    <ScalarVariable name="state.span[4].w[3]" valueReference="557" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 3">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 558 -->
    <ScalarVariable name="state.span[4].w[4]" valueReference="558" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 4">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 559 -->
    <ScalarVariable name="state.span[4].w[5]" valueReference="559" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 5">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 560 -->
    <ScalarVariable name="state.span[4].w[6]" valueReference="560" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 6">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 561 -->
    <ScalarVariable name="state.span[4].w[7]" valueReference="561" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 7">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 562 -->
    <ScalarVariable name="state.span[4].w[8]" valueReference="562" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 8">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 563 -->
    <ScalarVariable name="state.span[4].w[9]" valueReference="563" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 9">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 564 -->
    <ScalarVariable name="state.span[4].w[10]" valueReference="564" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 10">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 565 -->
    <ScalarVariable name="state.span[4].w[11]" valueReference="565" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 11">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 566 -->
    <ScalarVariable name="state.span[4].w[12]" valueReference="566" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 12">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 567 -->
    <ScalarVariable name="state.span[4].w[13]" valueReference="567" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 13">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 568 -->
    <ScalarVariable name="state.span[4].w[14]" valueReference="568" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 14">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 569 -->
    <ScalarVariable name="state.span[4].w[15]" valueReference="569" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 15">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 570 -->
    <ScalarVariable name="state.span[4].w[16]" valueReference="570" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 16">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 571 -->
    <ScalarVariable name="state.span[4].w[17]" valueReference="571" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 17">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 572 -->
    <ScalarVariable name="state.span[4].w[18]" valueReference="572" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 18">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 573 -->
    <ScalarVariable name="state.span[4].w[19]" valueReference="573" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 19">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 574 -->
    <ScalarVariable name="state.span[4].w[20]" valueReference="574" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 20">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 575 -->
    <ScalarVariable name="state.span[4].w[21]" valueReference="575" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 21">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 576 -->
    <ScalarVariable name="state.span[4].w[22]" valueReference="576" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 22">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 577 -->
    <ScalarVariable name="state.span[4].w[23]" valueReference="577" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 23">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 578 -->
    <ScalarVariable name="state.span[4].w[24]" valueReference="578" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 24">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 579 -->
    <ScalarVariable name="state.span[4].w[25]" valueReference="579" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 25">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 580 -->
    <ScalarVariable name="state.span[4].w[26]" valueReference="580" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 26">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 581 -->
    <ScalarVariable name="state.span[4].w[27]" valueReference="581" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 27">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 582 -->
    <ScalarVariable name="state.span[4].w[28]" valueReference="582" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 28">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 583 -->
    <ScalarVariable name="state.span[4].w[29]" valueReference="583" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 29">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 584 -->
    <ScalarVariable name="state.span[4].w[30]" valueReference="584" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 30">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 585 -->
    <ScalarVariable name="state.span[4].w[31]" valueReference="585" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 31">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 586 -->
    <ScalarVariable name="state.span[4].w[32]" valueReference="586" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 32">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 587 -->
    <ScalarVariable name="state.span[4].w[33]" valueReference="587" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 33">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 588 -->
    <ScalarVariable name="state.span[4].w[34]" valueReference="588" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 34">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 589 -->
    <ScalarVariable name="state.span[4].w[35]" valueReference="589" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 35">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 590 -->
    <ScalarVariable name="state.span[4].w[36]" valueReference="590" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 36">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 591 -->
    <ScalarVariable name="state.span[4].w[37]" valueReference="591" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 37">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 592 -->
    <ScalarVariable name="state.span[4].w[38]" valueReference="592" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 38">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 593 -->
    <ScalarVariable name="state.span[4].w[39]" valueReference="593" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 39">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 594 -->
    <ScalarVariable name="state.span[4].w[40]" valueReference="594" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 40">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 595 -->
    <ScalarVariable name="state.span[4].w[41]" valueReference="595" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 41">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 596 -->
    <ScalarVariable name="state.span[4].w[42]" valueReference="596" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 42">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 597 -->
    <ScalarVariable name="state.span[4].w[43]" valueReference="597" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 43">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 598 -->
    <ScalarVariable name="state.span[4].w[44]" valueReference="598" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 44">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 599 -->
    <ScalarVariable name="state.span[4].w[45]" valueReference="599" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 45">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 600 -->
    <ScalarVariable name="state.span[4].w[46]" valueReference="600" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 46">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 601 -->
    <ScalarVariable name="state.span[4].w[47]" valueReference="601" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 47">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 602 -->
    <ScalarVariable name="state.span[4].w[48]" valueReference="602" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 48">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 603 -->
    <ScalarVariable name="state.span[4].w[49]" valueReference="603" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 49">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 604 -->
    <ScalarVariable name="state.span[4].wdot[1]" valueReference="604" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 1">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 605 -->
    <ScalarVariable name="state.span[4].wdot[2]" valueReference="605" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 2">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 606 -->
    <ScalarVariable name="state.span[4].wdot[3]" valueReference="606" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 3">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 607 -->
    <ScalarVariable name="state.span[4].wdot[4]" valueReference="607" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 4">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 608 -->
    <ScalarVariable name="state.span[4].wdot[5]" valueReference="608" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 5">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 609 -->
    <ScalarVariable name="state.span[4].wdot[6]" valueReference="609" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 6">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 610 -->
    <ScalarVariable name="state.span[4].wdot[7]" valueReference="610" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 7">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 611 -->
    <ScalarVariable name="state.span[4].wdot[8]" valueReference="611" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 8">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 612 -->
    <ScalarVariable name="state.span[4].wdot[9]" valueReference="612" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 9">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 613 -->
    <ScalarVariable name="state.span[4].wdot[10]" valueReference="613" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 10">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 614 -->
    <ScalarVariable name="state.span[4].wdot[11]" valueReference="614" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 11">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 615 -->
    <ScalarVariable name="state.span[4].wdot[12]" valueReference="615" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 12">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 616 -->
    <ScalarVariable name="state.span[4].wdot[13]" valueReference="616" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 13">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 617 -->
    <ScalarVariable name="state.span[4].wdot[14]" valueReference="617" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 14">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 618 -->
    <ScalarVariable name="state.span[4].wdot[15]" valueReference="618" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 15">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 619 -->
    <ScalarVariable name="state.span[4].wdot[16]" valueReference="619" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 16">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 620 -->
    <ScalarVariable name="state.span[4].wdot[17]" valueReference="620" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 17">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 621 -->
    <ScalarVariable name="state.span[4].wdot[18]" valueReference="621" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 18">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 622 -->
    <ScalarVariable name="state.span[4].wdot[19]" valueReference="622" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 19">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 623 -->
    <ScalarVariable name="state.span[4].wdot[20]" valueReference="623" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 20">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 624 -->
    <ScalarVariable name="state.span[4].wdot[21]" valueReference="624" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 21">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 625 -->
    <ScalarVariable name="state.span[4].wdot[22]" valueReference="625" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 22">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 626 -->
    <ScalarVariable name="state.span[4].wdot[23]" valueReference="626" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 23">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 627 -->
    <ScalarVariable name="state.span[4].wdot[24]" valueReference="627" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 24">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 628 -->
    <ScalarVariable name="state.span[4].wdot[25]" valueReference="628" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 25">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 629 -->
    <ScalarVariable name="state.span[4].wdot[26]" valueReference="629" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 26">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 630 -->
    <ScalarVariable name="state.span[4].wdot[27]" valueReference="630" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 27">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 631 -->
    <ScalarVariable name="state.span[4].wdot[28]" valueReference="631" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 28">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 632 -->
    <ScalarVariable name="state.span[4].wdot[29]" valueReference="632" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 29">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 633 -->
    <ScalarVariable name="state.span[4].wdot[30]" valueReference="633" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 30">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 634 -->
    <ScalarVariable name="state.span[4].wdot[31]" valueReference="634" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 31">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 635 -->
    <ScalarVariable name="state.span[4].wdot[32]" valueReference="635" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 32">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 636 -->
    <ScalarVariable name="state.span[4].wdot[33]" valueReference="636" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 33">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 637 -->
    <ScalarVariable name="state.span[4].wdot[34]" valueReference="637" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 34">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 638 -->
    <ScalarVariable name="state.span[4].wdot[35]" valueReference="638" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 35">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 639 -->
    <ScalarVariable name="state.span[4].wdot[36]" valueReference="639" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 36">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 640 -->
    <ScalarVariable name="state.span[4].wdot[37]" valueReference="640" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 37">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 641 -->
    <ScalarVariable name="state.span[4].wdot[38]" valueReference="641" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 38">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 642 -->
    <ScalarVariable name="state.span[4].wdot[39]" valueReference="642" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 39">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 643 -->
    <ScalarVariable name="state.span[4].wdot[40]" valueReference="643" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 40">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 644 -->
    <ScalarVariable name="state.span[4].wdot[41]" valueReference="644" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 41">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 645 -->
    <ScalarVariable name="state.span[4].wdot[42]" valueReference="645" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 42">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 646 -->
    <ScalarVariable name="state.span[4].wdot[43]" valueReference="646" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 43">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 647 -->
    <ScalarVariable name="state.span[4].wdot[44]" valueReference="647" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 44">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 648 -->
    <ScalarVariable name="state.span[4].wdot[45]" valueReference="648" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 45">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 649 -->
    <ScalarVariable name="state.span[4].wdot[46]" valueReference="649" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 46">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 650 -->
    <ScalarVariable name="state.span[4].wdot[47]" valueReference="650" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 47">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 651 -->
    <ScalarVariable name="state.span[4].wdot[48]" valueReference="651" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 48">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 652 -->
    <ScalarVariable name="state.span[4].wdot[49]" valueReference="652" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 49">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 653 -->
    <ScalarVariable name="state.span[5].w[1]" valueReference="653" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 1">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 654 -->
    <ScalarVariable name="state.span[5].w[2]" valueReference="654" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 2">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 655 -->
    <ScalarVariable name="state.span[5].w[3]" valueReference="655" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 3">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 656 -->
    <ScalarVariable name="state.span[5].w[4]" valueReference="656" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 4">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 657 -->
    <ScalarVariable name="state.span[5].w[5]" valueReference="657" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 5">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 658 -->
    <ScalarVariable name="state.span[5].w[6]" valueReference="658" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 6">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 659 -->
    <ScalarVariable name="state.span[5].w[7]" valueReference="659" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 7">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 660 -->
    <ScalarVariable name="state.span[5].w[8]" valueReference="660" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 8">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 661 -->
    <ScalarVariable name="state.span[5].w[9]" valueReference="661" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 9">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 662 -->
    <ScalarVariable name="state.span[5].w[10]" valueReference="662" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 10">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 663 -->
    <ScalarVariable name="state.span[5].w[11]" valueReference="663" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 11">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 664 -->
    <ScalarVariable name="state.span[5].w[12]" valueReference="664" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 12">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 665 -->
    <ScalarVariable name="state.span[5].w[13]" valueReference="665" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 13">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 666 -->
    <ScalarVariable name="state.span[5].w[14]" valueReference="666" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 14">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 667 -->
    <ScalarVariable name="state.span[5].w[15]" valueReference="667" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 15">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 668 -->
    <ScalarVariable name="state.span[5].w[16]" valueReference="668" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 16">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 669 -->
    <ScalarVariable name="state.span[5].w[17]" valueReference="669" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 17">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 670 -->
    <ScalarVariable name="state.span[5].w[18]" valueReference="670" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 18">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 671 -->
    <ScalarVariable name="state.span[5].w[19]" valueReference="671" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 19">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 672 -->
    <ScalarVariable name="state.span[5].w[20]" valueReference="672" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 20">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 673 -->
    <ScalarVariable name="state.span[5].w[21]" valueReference="673" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 21">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 674 -->
    <ScalarVariable name="state.span[5].w[22]" valueReference="674" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 22">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 675 -->
    <ScalarVariable name="state.span[5].w[23]" valueReference="675" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 23">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 676 -->
    <ScalarVariable name="state.span[5].w[24]" valueReference="676" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 24">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 677 -->
    <ScalarVariable name="state.span[5].w[25]" valueReference="677" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 25">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 678 -->
    <ScalarVariable name="state.span[5].w[26]" valueReference="678" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 26">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 679 -->
    <ScalarVariable name="state.span[5].w[27]" valueReference="679" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 27">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 680 -->
    <ScalarVariable name="state.span[5].w[28]" valueReference="680" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 28">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 681 -->
    <ScalarVariable name="state.span[5].w[29]" valueReference="681" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 29">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 682 -->
    <ScalarVariable name="state.span[5].w[30]" valueReference="682" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 30">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 683 -->
    <ScalarVariable name="state.span[5].w[31]" valueReference="683" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 31">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 684 -->
    <ScalarVariable name="state.span[5].w[32]" valueReference="684" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 32">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 685 -->
    <ScalarVariable name="state.span[5].w[33]" valueReference="685" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 33">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 686 -->
    <ScalarVariable name="state.span[5].w[34]" valueReference="686" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 34">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 687 -->
    <ScalarVariable name="state.span[5].w[35]" valueReference="687" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 35">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 688 -->
    <ScalarVariable name="state.span[5].w[36]" valueReference="688" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 36">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 689 -->
    <ScalarVariable name="state.span[5].w[37]" valueReference="689" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 37">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 690 -->
    <ScalarVariable name="state.span[5].w[38]" valueReference="690" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 38">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 691 -->
    <ScalarVariable name="state.span[5].w[39]" valueReference="691" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 39">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 692 -->
    <ScalarVariable name="state.span[5].w[40]" valueReference="692" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 40">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 693 -->
    <ScalarVariable name="state.span[5].w[41]" valueReference="693" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 41">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 694 -->
    <ScalarVariable name="state.span[5].w[42]" valueReference="694" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 42">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 695 -->
    <ScalarVariable name="state.span[5].w[43]" valueReference="695" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 43">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 696 -->
    <ScalarVariable name="state.span[5].w[44]" valueReference="696" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 44">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 697 -->
    <ScalarVariable name="state.span[5].w[45]" valueReference="697" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 45">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 698 -->
    <ScalarVariable name="state.span[5].w[46]" valueReference="698" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 46">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 699 -->
    <ScalarVariable name="state.span[5].w[47]" valueReference="699" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 47">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 700 -->
    <ScalarVariable name="state.span[5].w[48]" valueReference="700" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 48">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 701 -->
    <ScalarVariable name="state.span[5].w[49]" valueReference="701" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[5] at grid node 49">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 702 -->
    <ScalarVariable name="state.span[5].wdot[1]" valueReference="702" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 1">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 703 -->
    <ScalarVariable name="state.span[5].wdot[2]" valueReference="703" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 2">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 704 -->
    <ScalarVariable name="state.span[5].wdot[3]" valueReference="704" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 3">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 705 -->
    <ScalarVariable name="state.span[5].wdot[4]" valueReference="705" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 4">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 706 -->
    <ScalarVariable name="state.span[5].wdot[5]" valueReference="706" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 5">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 707 -->
    <ScalarVariable name="state.span[5].wdot[6]" valueReference="707" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 6">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 708 -->
    <ScalarVariable name="state.span[5].wdot[7]" valueReference="708" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 7">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 709 -->
    <ScalarVariable name="state.span[5].wdot[8]" valueReference="709" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 8">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 710 -->
    <ScalarVariable name="state.span[5].wdot[9]" valueReference="710" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 9">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 711 -->
    <ScalarVariable name="state.span[5].wdot[10]" valueReference="711" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 10">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 712 -->
    <ScalarVariable name="state.span[5].wdot[11]" valueReference="712" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 11">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 713 -->
    <ScalarVariable name="state.span[5].wdot[12]" valueReference="713" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 12">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 714 -->
    <ScalarVariable name="state.span[5].wdot[13]" valueReference="714" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 13">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 715 -->
    <ScalarVariable name="state.span[5].wdot[14]" valueReference="715" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 14">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 716 -->
    <ScalarVariable name="state.span[5].wdot[15]" valueReference="716" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 15">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 717 -->
    <ScalarVariable name="state.span[5].wdot[16]" valueReference="717" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 16">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 718 -->
    <ScalarVariable name="state.span[5].wdot[17]" valueReference="718" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 17">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 719 -->
    <ScalarVariable name="state.span[5].wdot[18]" valueReference="719" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 18">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 720 -->
    <ScalarVariable name="state.span[5].wdot[19]" valueReference="720" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 19">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 721 -->
    <ScalarVariable name="state.span[5].wdot[20]" valueReference="721" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 20">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 722 -->
    <ScalarVariable name="state.span[5].wdot[21]" valueReference="722" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 21">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 723 -->
    <ScalarVariable name="state.span[5].wdot[22]" valueReference="723" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 22">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 724 -->
    <ScalarVariable name="state.span[5].wdot[23]" valueReference="724" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 23">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 725 -->
    <ScalarVariable name="state.span[5].wdot[24]" valueReference="725" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 24">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 726 -->
    <ScalarVariable name="state.span[5].wdot[25]" valueReference="726" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 25">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 727 -->
    <ScalarVariable name="state.span[5].wdot[26]" valueReference="727" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 26">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 728 -->
    <ScalarVariable name="state.span[5].wdot[27]" valueReference="728" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 27">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 729 -->
    <ScalarVariable name="state.span[5].wdot[28]" valueReference="729" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 28">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 730 -->
    <ScalarVariable name="state.span[5].wdot[29]" valueReference="730" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 29">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 731 -->
    <ScalarVariable name="state.span[5].wdot[30]" valueReference="731" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 30">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 732 -->
    <ScalarVariable name="state.span[5].wdot[31]" valueReference="732" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 31">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 733 -->
    <ScalarVariable name="state.span[5].wdot[32]" valueReference="733" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 32">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 734 -->
    <ScalarVariable name="state.span[5].wdot[33]" valueReference="734" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 33">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 735 -->
    <ScalarVariable name="state.span[5].wdot[34]" valueReference="735" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 34">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 736 -->
    <ScalarVariable name="state.span[5].wdot[35]" valueReference="736" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 35">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 737 -->
    <ScalarVariable name="state.span[5].wdot[36]" valueReference="737" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 36">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 738 -->
    <ScalarVariable name="state.span[5].wdot[37]" valueReference="738" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 37">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 739 -->
    <ScalarVariable name="state.span[5].wdot[38]" valueReference="739" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 38">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 740 -->
    <ScalarVariable name="state.span[5].wdot[39]" valueReference="740" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 39">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 741 -->
    <ScalarVariable name="state.span[5].wdot[40]" valueReference="741" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 40">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 742 -->
    <ScalarVariable name="state.span[5].wdot[41]" valueReference="742" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 41">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 743 -->
    <ScalarVariable name="state.span[5].wdot[42]" valueReference="743" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 42">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 744 -->
    <ScalarVariable name="state.span[5].wdot[43]" valueReference="744" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 43">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 745 -->
    <ScalarVariable name="state.span[5].wdot[44]" valueReference="745" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 44">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 746 -->
    <ScalarVariable name="state.span[5].wdot[45]" valueReference="746" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 45">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 747 -->
    <ScalarVariable name="state.span[5].wdot[46]" valueReference="747" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 46">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 748 -->
    <ScalarVariable name="state.span[5].wdot[47]" valueReference="748" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 47">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 749 -->
    <ScalarVariable name="state.span[5].wdot[48]" valueReference="749" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 48">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 750 -->
    <ScalarVariable name="state.span[5].wdot[49]" valueReference="750" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[5] at grid node 49">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 751 -->
    <ScalarVariable name="der(state.unwinder.theta)" valueReference="751" causality="local" variability="continuous" initial="calculated" description="time derivative of state.unwinder.theta">
      <Real unit="rad/s" derivative="244"/>
    </ScalarVariable>
    <!-- 752 -->
    <ScalarVariable name="der(state.unwinder.Omega)" valueReference="752" causality="local" variability="continuous" initial="calculated" description="time derivative of state.unwinder.Omega">
      <Real unit="rad/s2" derivative="245"/>
    </ScalarVariable>
    <!-- 753 -->
    <ScalarVariable name="der(state.idler1.theta)" valueReference="753" causality="local" variability="continuous" initial="calculated" description="time derivative of state.idler1.theta">
      <Real unit="rad/s" derivative="246"/>
    </ScalarVariable>
    <!-- 754 -->
    <ScalarVariable name="der(state.idler1.Omega)" valueReference="754" causality="local" variability="continuous" initial="calculated" description="time derivative of state.idler1.Omega">
      <Real unit="rad/s2" derivative="247"/>
    </ScalarVariable>
    <!-- 755 -->
    <ScalarVariable name="der(state.pull1.theta)" valueReference="755" causality="local" variability="continuous" initial="calculated" description="time derivative of state.pull1.theta">
      <Real unit="rad/s" derivative="248"/>
    </ScalarVariable>
    <!-- 756 -->
    <ScalarVariable name="der(state.pull1.Omega)" valueReference="756" causality="local" variability="continuous" initial="calculated" description="time derivative of state.pull1.Omega">
      <Real unit="rad/s2" derivative="249"/>
    </ScalarVariable>
    <!-- 757 -->
    <ScalarVariable name="der(state.pull2.theta)" valueReference="757" causality="local" variability="continuous" initial="calculated" description="time derivative of state.pull2.theta">
      <Real unit="rad/s" derivative="250"/>
    </ScalarVariable>
    <!-- 758 -->
    <ScalarVariable name="der(state.pull2.Omega)" valueReference="758" causality="local" variability="continuous" initial="calculated" description="time derivative of state.pull2.Omega">
      <Real unit="rad/s2" derivative="251"/>
    </ScalarVariable>
    <!-- 759 -->
    <ScalarVariable name="der(state.idler2.theta)" valueReference="759" causality="local" variability="continuous" initial="calculated" description="time derivative of state.idler2.theta">
      <Real unit="rad/s" derivative="252"/>
    </ScalarVariable>
    <!-- 760 -->
    <ScalarVariable name="der(state.idler2.Omega)" valueReference="760" causality="local" variability="continuous" initial="calculated" description="time derivative of state.idler2.Omega">
      <Real unit="rad/s2" derivative="253"/>
    </ScalarVariable>
    <!-- 761 -->
    <ScalarVariable name="der(state.rewinder.theta)" valueReference="761" causality="local" variability="continuous" initial="calculated" description="time derivative of state.rewinder.theta">
      <Real unit="rad/s" derivative="254"/>
    </ScalarVariable>
    <!-- 762 -->
    <ScalarVariable name="der(state.rewinder.Omega)" valueReference="762" causality="local" variability="continuous" initial="calculated" description="time derivative of state.rewinder.Omega">
      <Real unit="rad/s2" derivative="255"/>
    </ScalarVariable>
    <!-- 763 -->
    <ScalarVariable name="der(state.span[1].T_elastic)" valueReference="763" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].T_elastic">
      <Real unit="N/s" derivative="256"/>
    </ScalarVariable>
    <!-- 764 -->
    <ScalarVariable name="der(state.span[2].T_elastic)" valueReference="764" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].T_elastic">
      <Real unit="N/s" derivative="257"/>
    </ScalarVariable>
    <!-- 765 -->
    <ScalarVariable name="der(state.span[3].T_elastic)" valueReference="765" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].T_elastic">
      <Real unit="N/s" derivative="258"/>
    </ScalarVariable>
    <!-- 766 -->
    <ScalarVariable name="der(state.span[4].T_elastic)" valueReference="766" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].T_elastic">
      <Real unit="N/s" derivative="259"/>
    </ScalarVariable>
    <!-- 767 -->
    <ScalarVariable name="der(state.span[5].T_elastic)" valueReference="767" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].T_elastic">
      <Real unit="N/s" derivative="260"/>
    </ScalarVariable>
    <!-- 768 -->
    <ScalarVariable name="der(state.span[1].w[1])" valueReference="768" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[1]">
      <Real unit="m/s" derivative="261"/>
    </ScalarVariable>
    <!-- 769 -->
    <ScalarVariable name="der(state.span[1].w[2])" valueReference="769" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[2]">
      <Real unit="m/s" derivative="262"/>
    </ScalarVariable>
    <!-- 770 -->
    <ScalarVariable name="der(state.span[1].w[3])" valueReference="770" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[3]">
      <Real unit="m/s" derivative="263"/>
    </ScalarVariable>
    <!-- 771 -->
    <ScalarVariable name="der(state.span[1].w[4])" valueReference="771" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[4]">
      <Real unit="m/s" derivative="264"/>
    </ScalarVariable>
    <!-- 772 -->
    <ScalarVariable name="der(state.span[1].w[5])" valueReference="772" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[5]">
      <Real unit="m/s" derivative="265"/>
    </ScalarVariable>
    <!-- 773 -->
    <ScalarVariable name="der(state.span[1].w[6])" valueReference="773" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[6]">
      <Real unit="m/s" derivative="266"/>
    </ScalarVariable>
    <!-- 774 -->
    <ScalarVariable name="der(state.span[1].w[7])" valueReference="774" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[7]">
      <Real unit="m/s" derivative="267"/>
    </ScalarVariable>
    <!-- 775 -->
    <ScalarVariable name="der(state.span[1].w[8])" valueReference="775" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[8]">
      <Real unit="m/s" derivative="268"/>
    </ScalarVariable>
    <!-- 776 -->
    <ScalarVariable name="der(state.span[1].w[9])" valueReference="776" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[9]">
      <Real unit="m/s" derivative="269"/>
    </ScalarVariable>
    <!-- 777 -->
    <ScalarVariable name="der(state.span[1].w[10])" valueReference="777" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[10]">
      <Real unit="m/s" derivative="270"/>
    </ScalarVariable>
    <!-- 778 -->
    <ScalarVariable name="der(state.span[1].w[11])" valueReference="778" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[11]">
      <Real unit="m/s" derivative="271"/>
    </ScalarVariable>
    <!-- 779 -->
    <ScalarVariable name="der(state.span[1].w[12])" valueReference="779" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[12]">
      <Real unit="m/s" derivative="272"/>
    </ScalarVariable>
    <!-- 780 -->
    <ScalarVariable name="der(state.span[1].w[13])" valueReference="780" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[13]">
      <Real unit="m/s" derivative="273"/>
    </ScalarVariable>
    <!-- 781 -->
    <ScalarVariable name="der(state.span[1].w[14])" valueReference="781" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[14]">
      <Real unit="m/s" derivative="274"/>
    </ScalarVariable>
    <!-- 782 -->
    <ScalarVariable name="der(state.span[1].w[15])" valueReference="782" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[15]">
      <Real unit="m/s" derivative="275"/>
    </ScalarVariable>
    <!-- 783 -->
    <ScalarVariable name="der(state.span[1].w[16])" valueReference="783" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[16]">
      <Real unit="m/s" derivative="276"/>
    </ScalarVariable>
    <!-- 784 -->
    <ScalarVariable name="der(state.span[1].w[17])" valueReference="784" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[17]">
      <Real unit="m/s" derivative="277"/>
    </ScalarVariable>
    <!-- 785 -->
    <ScalarVariable name="der(state.span[1].w[18])" valueReference="785" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[18]">
      <Real unit="m/s" derivative="278"/>
    </ScalarVariable>
    <!-- 786 -->
    <ScalarVariable name="der(state.span[1].w[19])" valueReference="786" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[19]">
      <Real unit="m/s" derivative="279"/>
    </ScalarVariable>
    <!-- 787 -->
    <ScalarVariable name="der(state.span[1].w[20])" valueReference="787" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[20]">
      <Real unit="m/s" derivative="280"/>
    </ScalarVariable>
    <!-- 788 -->
    <ScalarVariable name="der(state.span[1].w[21])" valueReference="788" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[21]">
      <Real unit="m/s" derivative="281"/>
    </ScalarVariable>
    <!-- 789 -->
    <ScalarVariable name="der(state.span[1].w[22])" valueReference="789" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[22]">
      <Real unit="m/s" derivative="282"/>
    </ScalarVariable>
    <!-- 790 -->
    <ScalarVariable name="der(state.span[1].w[23])" valueReference="790" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[23]">
      <Real unit="m/s" derivative="283"/>
    </ScalarVariable>
    <!-- 791 -->
    <ScalarVariable name="der(state.span[1].w[24])" valueReference="791" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[24]">
      <Real unit="m/s" derivative="284"/>
    </ScalarVariable>
    <!-- 792 -->
    <ScalarVariable name="der(state.span[1].w[25])" valueReference="792" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[25]">
      <Real unit="m/s" derivative="285"/>
    </ScalarVariable>
    <!-- 793 -->
    <ScalarVariable name="der(state.span[1].w[26])" valueReference="793" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[26]">
      <Real unit="m/s" derivative="286"/>
    </ScalarVariable>
    <!-- 794 -->
    <ScalarVariable name="der(state.span[1].w[27])" valueReference="794" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[27]">
      <Real unit="m/s" derivative="287"/>
    </ScalarVariable>
    <!-- 795 -->
    <ScalarVariable name="der(state.span[1].w[28])" valueReference="795" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[28]">
      <Real unit="m/s" derivative="288"/>
    </ScalarVariable>
    <!-- 796 -->
    <ScalarVariable name="der(state.span[1].w[29])" valueReference="796" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[29]">
      <Real unit="m/s" derivative="289"/>
    </ScalarVariable>
    <!-- 797 -->
    <ScalarVariable name="der(state.span[1].w[30])" valueReference="797" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[30]">
      <Real unit="m/s" derivative="290"/>
    </ScalarVariable>
    <!-- 798 -->
    <ScalarVariable name="der(state.span[1].w[31])" valueReference="798" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[31]">
      <Real unit="m/s" derivative="291"/>
    </ScalarVariable>
    <!-- 799 -->
    <ScalarVariable name="der(state.span[1].w[32])" valueReference="799" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[32]">
      <Real unit="m/s" derivative="292"/>
    </ScalarVariable>
    <!-- 800 -->
    <ScalarVariable name="der(state.span[1].w[33])" valueReference="800" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[33]">
      <Real unit="m/s" derivative="293"/>
    </ScalarVariable>
    <!-- 801 -->
    <ScalarVariable name="der(state.span[1].w[34])" valueReference="801" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[34]">
      <Real unit="m/s" derivative="294"/>
    </ScalarVariable>
    <!-- 802 -->
    <ScalarVariable name="der(state.span[1].w[35])" valueReference="802" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[35]">
      <Real unit="m/s" derivative="295"/>
    </ScalarVariable>
    <!-- 803 -->
    <ScalarVariable name="der(state.span[1].w[36])" valueReference="803" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[36]">
      <Real unit="m/s" derivative="296"/>
    </ScalarVariable>
    <!-- 804 -->
    <ScalarVariable name="der(state.span[1].w[37])" valueReference="804" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[37]">
      <Real unit="m/s" derivative="297"/>
    </ScalarVariable>
    <!-- 805 -->
    <ScalarVariable name="der(state.span[1].w[38])" valueReference="805" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[38]">
      <Real unit="m/s" derivative="298"/>
    </ScalarVariable>
    <!-- 806 -->
    <ScalarVariable name="der(state.span[1].w[39])" valueReference="806" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[39]">
      <Real unit="m/s" derivative="299"/>
    </ScalarVariable>
    <!-- 807 -->
    <ScalarVariable name="der(state.span[1].w[40])" valueReference="807" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[40]">
      <Real unit="m/s" derivative="300"/>
    </ScalarVariable>
    <!-- 808 -->
    <ScalarVariable name="der(state.span[1].w[41])" valueReference="808" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[41]">
      <Real unit="m/s" derivative="301"/>
    </ScalarVariable>
    <!-- 809 -->
    <ScalarVariable name="der(state.span[1].w[42])" valueReference="809" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[42]">
      <Real unit="m/s" derivative="302"/>
    </ScalarVariable>
    <!-- 810 -->
    <ScalarVariable name="der(state.span[1].w[43])" valueReference="810" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[43]">
      <Real unit="m/s" derivative="303"/>
    </ScalarVariable>
    <!-- 811 -->
    <ScalarVariable name="der(state.span[1].w[44])" valueReference="811" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[44]">
      <Real unit="m/s" derivative="304"/>
    </ScalarVariable>
    <!-- 812 -->
    <ScalarVariable name="der(state.span[1].w[45])" valueReference="812" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[45]">
      <Real unit="m/s" derivative="305"/>
    </ScalarVariable>
    <!-- 813 -->
    <ScalarVariable name="der(state.span[1].w[46])" valueReference="813" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[46]">
      <Real unit="m/s" derivative="306"/>
    </ScalarVariable>
    <!-- 814 -->
    <ScalarVariable name="der(state.span[1].w[47])" valueReference="814" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[47]">
      <Real unit="m/s" derivative="307"/>
    </ScalarVariable>
    <!-- 815 -->
    <ScalarVariable name="der(state.span[1].w[48])" valueReference="815" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[48]">
      <Real unit="m/s" derivative="308"/>
    </ScalarVariable>
    <!-- 816 -->
    <ScalarVariable name="der(state.span[1].w[49])" valueReference="816" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[49]">
      <Real unit="m/s" derivative="309"/>
    </ScalarVariable>
    <!-- 817 -->
    <ScalarVariable name="der(state.span[1].wdot[1])" valueReference="817" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[1]">
      <Real unit="m/s2" derivative="310"/>
    </ScalarVariable>
    <!-- 818 -->
    <ScalarVariable name="der(state.span[1].wdot[2])" valueReference="818" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[2]">
      <Real unit="m/s2" derivative="311"/>
    </ScalarVariable>
    <!-- 819 -->
    <ScalarVariable name="der(state.span[1].wdot[3])" valueReference="819" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[3]">
      <Real unit="m/s2" derivative="312"/>
    </ScalarVariable>
    <!-- 820 -->
    <ScalarVariable name="der(state.span[1].wdot[4])" valueReference="820" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[4]">
      <Real unit="m/s2" derivative="313"/>
    </ScalarVariable>
    <!-- 821 -->
    <ScalarVariable name="der(state.span[1].wdot[5])" valueReference="821" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[5]">
      <Real unit="m/s2" derivative="314"/>
    </ScalarVariable>
    <!-- 822 -->
    <ScalarVariable name="der(state.span[1].wdot[6])" valueReference="822" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[6]">
      <Real unit="m/s2" derivative="315"/>
    </ScalarVariable>
    <!-- 823 -->
    <ScalarVariable name="der(state.span[1].wdot[7])" valueReference="823" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[7]">
      <Real unit="m/s2" derivative="316"/>
    </ScalarVariable>
    <!-- 824 -->
    <ScalarVariable name="der(state.span[1].wdot[8])" valueReference="824" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[8]">
      <Real unit="m/s2" derivative="317"/>
    </ScalarVariable>
    <!-- 825 -->
    <ScalarVariable name="der(state.span[1].wdot[9])" valueReference="825" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[9]">
      <Real unit="m/s2" derivative="318"/>
    </ScalarVariable>
    <!-- 826 -->
    <ScalarVariable name="der(state.span[1].wdot[10])" valueReference="826" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[10]">
      <Real unit="m/s2" derivative="319"/>
    </ScalarVariable>
    <!-- 827 -->
    <ScalarVariable name="der(state.span[1].wdot[11])" valueReference="827" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[11]">
      <Real unit="m/s2" derivative="320"/>
    </ScalarVariable>
    <!-- 828 -->
    <ScalarVariable name="der(state.span[1].wdot[12])" valueReference="828" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[12]">
      <Real unit="m/s2" derivative="321"/>
    </ScalarVariable>
    <!-- 829 -->
    <ScalarVariable name="der(state.span[1].wdot[13])" valueReference="829" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[13]">
      <Real unit="m/s2" derivative="322"/>
    </ScalarVariable>
    <!-- 830 -->
    <ScalarVariable name="der(state.span[1].wdot[14])" valueReference="830" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[14]">
      <Real unit="m/s2" derivative="323"/>
    </ScalarVariable>
    <!-- 831 -->
    <ScalarVariable name="der(state.span[1].wdot[15])" valueReference="831" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[15]">
      <Real unit="m/s2" derivative="324"/>
    </ScalarVariable>
    <!-- 832 -->
    <ScalarVariable name="der(state.span[1].wdot[16])" valueReference="832" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[16]">
      <Real unit="m/s2" derivative="325"/>
    </ScalarVariable>
    <!-- 833 -->
    <ScalarVariable name="der(state.span[1].wdot[17])" valueReference="833" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[17]">
      <Real unit="m/s2" derivative="326"/>
    </ScalarVariable>
    <!-- 834 -->
    <ScalarVariable name="der(state.span[1].wdot[18])" valueReference="834" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[18]">
      <Real unit="m/s2" derivative="327"/>
    </ScalarVariable>
    <!-- 835 -->
    <ScalarVariable name="der(state.span[1].wdot[19])" valueReference="835" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[19]">
      <Real unit="m/s2" derivative="328"/>
    </ScalarVariable>
    <!-- 836 -->
    <ScalarVariable name="der(state.span[1].wdot[20])" valueReference="836" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[20]">
      <Real unit="m/s2" derivative="329"/>
    </ScalarVariable>
    <!-- 837 -->
    <ScalarVariable name="der(state.span[1].wdot[21])" valueReference="837" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[21]">
      <Real unit="m/s2" derivative="330"/>
    </ScalarVariable>
    <!-- 838 -->
    <ScalarVariable name="der(state.span[1].wdot[22])" valueReference="838" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[22]">
      <Real unit="m/s2" derivative="331"/>
    </ScalarVariable>
    <!-- 839 -->
    <ScalarVariable name="der(state.span[1].wdot[23])" valueReference="839" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[23]">
      <Real unit="m/s2" derivative="332"/>
    </ScalarVariable>
    <!-- 840 -->
    <ScalarVariable name="der(state.span[1].wdot[24])" valueReference="840" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[24]">
      <Real unit="m/s2" derivative="333"/>
    </ScalarVariable>
    <!-- 841 -->
    <ScalarVariable name="der(state.span[1].wdot[25])" valueReference="841" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[25]">
      <Real unit="m/s2" derivative="334"/>
    </ScalarVariable>
    <!-- 842 -->
    <ScalarVariable name="der(state.span[1].wdot[26])" valueReference="842" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[26]">
      <Real unit="m/s2" derivative="335"/>
    </ScalarVariable>
    <!-- 843 -->
    <ScalarVariable name="der(state.span[1].wdot[27])" valueReference="843" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[27]">
      <Real unit="m/s2" derivative="336"/>
    </ScalarVariable>
    <!-- 844 -->
    <ScalarVariable name="der(state.span[1].wdot[28])" valueReference="844" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[28]">
      <Real unit="m/s2" derivative="337"/>
    </ScalarVariable>
    <!-- 845 -->
    <ScalarVariable name="der(state.span[1].wdot[29])" valueReference="845" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[29]">
      <Real unit="m/s2" derivative="338"/>
    </ScalarVariable>
    <!-- 846 -->
    <ScalarVariable name="der(state.span[1].wdot[30])" valueReference="846" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[30]">
      <Real unit="m/s2" derivative="339"/>
    </ScalarVariable>
    <!-- 847 -->
    <ScalarVariable name="der(state.span[1].wdot[31])" valueReference="847" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[31]">
      <Real unit="m/s2" derivative="340"/>
    </ScalarVariable>
    <!-- 848 -->
    <ScalarVariable name="der(state.span[1].wdot[32])" valueReference="848" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[32]">
      <Real unit="m/s2" derivative="341"/>
    </ScalarVariable>
    <!-- 849 -->
    <ScalarVariable name="der(state.span[1].wdot[33])" valueReference="849" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[33]">
      <Real unit="m/s2" derivative="342"/>
    </ScalarVariable>
    <!-- 850 -->
    <ScalarVariable name="der(state.span[1].wdot[34])" valueReference="850" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[34]">
      <Real unit="m/s2" derivative="343"/>
    </ScalarVariable>
    <!-- 851 -->
    <ScalarVariable name="der(state.span[1].wdot[35])" valueReference="851" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[35]">
      <Real unit="m/s2" derivative="344"/>
    </ScalarVariable>
    <!-- 852 -->
    <ScalarVariable name="der(state.span[1].wdot[36])" valueReference="852" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[36]">
      <Real unit="m/s2" derivative="345"/>
    </ScalarVariable>
    <!-- 853 -->
    <ScalarVariable name="der(state.span[1].wdot[37])" valueReference="853" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[37]">
      <Real unit="m/s2" derivative="346"/>
    </ScalarVariable>
    <!-- 854 -->
    <ScalarVariable name="der(state.span[1].wdot[38])" valueReference="854" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[38]">
      <Real unit="m/s2" derivative="347"/>
    </ScalarVariable>
    <!-- 855 -->
    <ScalarVariable name="der(state.span[1].wdot[39])" valueReference="855" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[39]">
      <Real unit="m/s2" derivative="348"/>
    </ScalarVariable>
    <!-- 856 -->
    <ScalarVariable name="der(state.span[1].wdot[40])" valueReference="856" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[40]">
      <Real unit="m/s2" derivative="349"/>
    </ScalarVariable>
    <!-- 857 -->
    <ScalarVariable name="der(state.span[1].wdot[41])" valueReference="857" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[41]">
      <Real unit="m/s2" derivative="350"/>
    </ScalarVariable>
    <!-- 858 -->
    <ScalarVariable name="der(state.span[1].wdot[42])" valueReference="858" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[42]">
      <Real unit="m/s2" derivative="351"/>
    </ScalarVariable>
    <!-- 859 -->
    <ScalarVariable name="der(state.span[1].wdot[43])" valueReference="859" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[43]">
      <Real unit="m/s2" derivative="352"/>
    </ScalarVariable>
    <!-- 860 -->
    <ScalarVariable name="der(state.span[1].wdot[44])" valueReference="860" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[44]">
      <Real unit="m/s2" derivative="353"/>
    </ScalarVariable>
    <!-- 861 -->
    <ScalarVariable name="der(state.span[1].wdot[45])" valueReference="861" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[45]">
      <Real unit="m/s2" derivative="354"/>
    </ScalarVariable>
    <!-- 862 -->
    <ScalarVariable name="der(state.span[1].wdot[46])" valueReference="862" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[46]">
      <Real unit="m/s2" derivative="355"/>
    </ScalarVariable>
    <!-- 863 -->
    <ScalarVariable name="der(state.span[1].wdot[47])" valueReference="863" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[47]">
      <Real unit="m/s2" derivative="356"/>
    </ScalarVariable>
    <!-- 864 -->
    <ScalarVariable name="der(state.span[1].wdot[48])" valueReference="864" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[48]">
      <Real unit="m/s2" derivative="357"/>
    </ScalarVariable>
    <!-- 865 -->
    <ScalarVariable name="der(state.span[1].wdot[49])" valueReference="865" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[49]">
      <Real unit="m/s2" derivative="358"/>
    </ScalarVariable>
    <!-- 866 -->
    <ScalarVariable name="der(state.span[2].w[1])" valueReference="866" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[1]">
      <Real unit="m/s" derivative="359"/>
    </ScalarVariable>
    <!-- 867 -->
    <ScalarVariable name="der(state.span[2].w[2])" valueReference="867" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[2]">
      <Real unit="m/s" derivative="360"/>
    </ScalarVariable>
    <!-- 868 -->
    <ScalarVariable name="der(state.span[2].w[3])" valueReference="868" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[3]">
      <Real unit="m/s" derivative="361"/>
    </ScalarVariable>
    <!-- 869 -->
    <ScalarVariable name="der(state.span[2].w[4])" valueReference="869" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[4]">
      <Real unit="m/s" derivative="362"/>
    </ScalarVariable>
    <!-- 870 -->
    <ScalarVariable name="der(state.span[2].w[5])" valueReference="870" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[5]">
      <Real unit="m/s" derivative="363"/>
    </ScalarVariable>
    <!-- 871 -->
    <ScalarVariable name="der(state.span[2].w[6])" valueReference="871" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[6]">
      <Real unit="m/s" derivative="364"/>
    </ScalarVariable>
    <!-- 872 -->
    <ScalarVariable name="der(state.span[2].w[7])" valueReference="872" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[7]">
      <Real unit="m/s" derivative="365"/>
    </ScalarVariable>
    <!-- 873 -->
    <ScalarVariable name="der(state.span[2].w[8])" valueReference="873" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[8]">
      <Real unit="m/s" derivative="366"/>
    </ScalarVariable>
    <!-- 874 -->
    <ScalarVariable name="der(state.span[2].w[9])" valueReference="874" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[9]">
      <Real unit="m/s" derivative="367"/>
    </ScalarVariable>
    <!-- 875 -->
    <ScalarVariable name="der(state.span[2].w[10])" valueReference="875" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[10]">
      <Real unit="m/s" derivative="368"/>
    </ScalarVariable>
    <!-- 876 -->
    <ScalarVariable name="der(state.span[2].w[11])" valueReference="876" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[11]">
      <Real unit="m/s" derivative="369"/>
    </ScalarVariable>
    <!-- 877 -->
    <ScalarVariable name="der(state.span[2].w[12])" valueReference="877" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[12]">
      <Real unit="m/s" derivative="370"/>
    </ScalarVariable>
    <!-- 878 -->
    <ScalarVariable name="der(state.span[2].w[13])" valueReference="878" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[13]">
      <Real unit="m/s" derivative="371"/>
    </ScalarVariable>
    <!-- 879 -->
    <ScalarVariable name="der(state.span[2].w[14])" valueReference="879" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[14]">
      <Real unit="m/s" derivative="372"/>
    </ScalarVariable>
    <!-- 880 -->
    <ScalarVariable name="der(state.span[2].w[15])" valueReference="880" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[15]">
      <Real unit="m/s" derivative="373"/>
    </ScalarVariable>
    <!-- 881 -->
    <ScalarVariable name="der(state.span[2].w[16])" valueReference="881" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[16]">
      <Real unit="m/s" derivative="374"/>
    </ScalarVariable>
    <!-- 882 -->
    <ScalarVariable name="der(state.span[2].w[17])" valueReference="882" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[17]">
      <Real unit="m/s" derivative="375"/>
    </ScalarVariable>
    <!-- 883 -->
    <ScalarVariable name="der(state.span[2].w[18])" valueReference="883" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[18]">
      <Real unit="m/s" derivative="376"/>
    </ScalarVariable>
    <!-- 884 -->
    <ScalarVariable name="der(state.span[2].w[19])" valueReference="884" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[19]">
      <Real unit="m/s" derivative="377"/>
    </ScalarVariable>
    <!-- 885 -->
    <ScalarVariable name="der(state.span[2].w[20])" valueReference="885" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[20]">
      <Real unit="m/s" derivative="378"/>
    </ScalarVariable>
    <!-- 886 -->
    <ScalarVariable name="der(state.span[2].w[21])" valueReference="886" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[21]">
      <Real unit="m/s" derivative="379"/>
    </ScalarVariable>
    <!-- 887 -->
    <ScalarVariable name="der(state.span[2].w[22])" valueReference="887" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[22]">
      <Real unit="m/s" derivative="380"/>
    </ScalarVariable>
    <!-- 888 -->
    <ScalarVariable name="der(state.span[2].w[23])" valueReference="888" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[23]">
      <Real unit="m/s" derivative="381"/>
    </ScalarVariable>
    <!-- 889 -->
    <ScalarVariable name="der(state.span[2].w[24])" valueReference="889" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[24]">
      <Real unit="m/s" derivative="382"/>
    </ScalarVariable>
    <!-- 890 -->
    <ScalarVariable name="der(state.span[2].w[25])" valueReference="890" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[25]">
      <Real unit="m/s" derivative="383"/>
    </ScalarVariable>
    <!-- 891 -->
    <ScalarVariable name="der(state.span[2].w[26])" valueReference="891" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[26]">
      <Real unit="m/s" derivative="384"/>
    </ScalarVariable>
    <!-- 892 -->
    <ScalarVariable name="der(state.span[2].w[27])" valueReference="892" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[27]">
      <Real unit="m/s" derivative="385"/>
    </ScalarVariable>
    <!-- 893 -->
    <ScalarVariable name="der(state.span[2].w[28])" valueReference="893" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[28]">
      <Real unit="m/s" derivative="386"/>
    </ScalarVariable>
    <!-- 894 -->
    <ScalarVariable name="der(state.span[2].w[29])" valueReference="894" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[29]">
      <Real unit="m/s" derivative="387"/>
    </ScalarVariable>
    <!-- 895 -->
    <ScalarVariable name="der(state.span[2].w[30])" valueReference="895" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[30]">
      <Real unit="m/s" derivative="388"/>
    </ScalarVariable>
    <!-- 896 -->
    <ScalarVariable name="der(state.span[2].w[31])" valueReference="896" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[31]">
      <Real unit="m/s" derivative="389"/>
    </ScalarVariable>
    <!-- 897 -->
    <ScalarVariable name="der(state.span[2].w[32])" valueReference="897" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[32]">
      <Real unit="m/s" derivative="390"/>
    </ScalarVariable>
    <!-- 898 -->
    <ScalarVariable name="der(state.span[2].w[33])" valueReference="898" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[33]">
      <Real unit="m/s" derivative="391"/>
    </ScalarVariable>
    <!-- 899 -->
    <ScalarVariable name="der(state.span[2].w[34])" valueReference="899" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[34]">
      <Real unit="m/s" derivative="392"/>
    </ScalarVariable>
    <!-- 900 -->
    <ScalarVariable name="der(state.span[2].w[35])" valueReference="900" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[35]">
      <Real unit="m/s" derivative="393"/>
    </ScalarVariable>
    <!-- 901 -->
    <ScalarVariable name="der(state.span[2].w[36])" valueReference="901" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[36]">
      <Real unit="m/s" derivative="394"/>
    </ScalarVariable>
    <!-- 902 -->
    <ScalarVariable name="der(state.span[2].w[37])" valueReference="902" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[37]">
      <Real unit="m/s" derivative="395"/>
    </ScalarVariable>
    <!-- 903 -->
    <ScalarVariable name="der(state.span[2].w[38])" valueReference="903" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[38]">
      <Real unit="m/s" derivative="396"/>
    </ScalarVariable>
    <!-- 904 -->
    <ScalarVariable name="der(state.span[2].w[39])" valueReference="904" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[39]">
      <Real unit="m/s" derivative="397"/>
    </ScalarVariable>
    <!-- 905 -->
    <ScalarVariable name="der(state.span[2].w[40])" valueReference="905" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[40]">
      <Real unit="m/s" derivative="398"/>
    </ScalarVariable>
    <!-- 906 -->
    <ScalarVariable name="der(state.span[2].w[41])" valueReference="906" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[41]">
      <Real unit="m/s" derivative="399"/>
    </ScalarVariable>
    <!-- 907 -->
    <ScalarVariable name="der(state.span[2].w[42])" valueReference="907" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[42]">
      <Real unit="m/s" derivative="400"/>
    </ScalarVariable>
    <!-- 908 -->
    <ScalarVariable name="der(state.span[2].w[43])" valueReference="908" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[43]">
      <Real unit="m/s" derivative="401"/>
    </ScalarVariable>
    <!-- 909 -->
    <ScalarVariable name="der(state.span[2].w[44])" valueReference="909" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[44]">
      <Real unit="m/s" derivative="402"/>
    </ScalarVariable>
    <!-- 910 -->
    <ScalarVariable name="der(state.span[2].w[45])" valueReference="910" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[45]">
      <Real unit="m/s" derivative="403"/>
    </ScalarVariable>
    <!-- 911 -->
    <ScalarVariable name="der(state.span[2].w[46])" valueReference="911" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[46]">
      <Real unit="m/s" derivative="404"/>
    </ScalarVariable>
    <!-- 912 -->
    <ScalarVariable name="der(state.span[2].w[47])" valueReference="912" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[47]">
      <Real unit="m/s" derivative="405"/>
    </ScalarVariable>
    <!-- 913 -->
    <ScalarVariable name="der(state.span[2].w[48])" valueReference="913" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[48]">
      <Real unit="m/s" derivative="406"/>
    </ScalarVariable>
    <!-- 914 -->
    <ScalarVariable name="der(state.span[2].w[49])" valueReference="914" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[49]">
      <Real unit="m/s" derivative="407"/>
    </ScalarVariable>
    <!-- 915 -->
    <ScalarVariable name="der(state.span[2].wdot[1])" valueReference="915" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[1]">
      <Real unit="m/s2" derivative="408"/>
    </ScalarVariable>
    <!-- 916 -->
    <ScalarVariable name="der(state.span[2].wdot[2])" valueReference="916" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[2]">
      <Real unit="m/s2" derivative="409"/>
    </ScalarVariable>
    <!-- 917 -->
    <ScalarVariable name="der(state.span[2].wdot[3])" valueReference="917" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[3]">
      <Real unit="m/s2" derivative="410"/>
    </ScalarVariable>
    <!-- 918 -->
    <ScalarVariable name="der(state.span[2].wdot[4])" valueReference="918" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[4]">
      <Real unit="m/s2" derivative="411"/>
    </ScalarVariable>
    <!-- 919 -->
    <ScalarVariable name="der(state.span[2].wdot[5])" valueReference="919" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[5]">
      <Real unit="m/s2" derivative="412"/>
    </ScalarVariable>
    <!-- 920 -->
    <ScalarVariable name="der(state.span[2].wdot[6])" valueReference="920" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[6]">
      <Real unit="m/s2" derivative="413"/>
    </ScalarVariable>
    <!-- 921 -->
    <ScalarVariable name="der(state.span[2].wdot[7])" valueReference="921" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[7]">
      <Real unit="m/s2" derivative="414"/>
    </ScalarVariable>
    <!-- 922 -->
    <ScalarVariable name="der(state.span[2].wdot[8])" valueReference="922" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[8]">
      <Real unit="m/s2" derivative="415"/>
    </ScalarVariable>
    <!-- 923 -->
    <ScalarVariable name="der(state.span[2].wdot[9])" valueReference="923" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[9]">
      <Real unit="m/s2" derivative="416"/>
    </ScalarVariable>
    <!-- 924 -->
    <ScalarVariable name="der(state.span[2].wdot[10])" valueReference="924" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[10]">
      <Real unit="m/s2" derivative="417"/>
    </ScalarVariable>
    <!-- 925 -->
    <ScalarVariable name="der(state.span[2].wdot[11])" valueReference="925" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[11]">
      <Real unit="m/s2" derivative="418"/>
    </ScalarVariable>
    <!-- 926 -->
    <ScalarVariable name="der(state.span[2].wdot[12])" valueReference="926" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[12]">
      <Real unit="m/s2" derivative="419"/>
    </ScalarVariable>
    <!-- 927 -->
    <ScalarVariable name="der(state.span[2].wdot[13])" valueReference="927" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[13]">
      <Real unit="m/s2" derivative="420"/>
    </ScalarVariable>
    <!-- 928 -->
    <ScalarVariable name="der(state.span[2].wdot[14])" valueReference="928" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[14]">
      <Real unit="m/s2" derivative="421"/>
    </ScalarVariable>
    <!-- 929 -->
    <ScalarVariable name="der(state.span[2].wdot[15])" valueReference="929" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[15]">
      <Real unit="m/s2" derivative="422"/>
    </ScalarVariable>
    <!-- 930 -->
    <ScalarVariable name="der(state.span[2].wdot[16])" valueReference="930" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[16]">
      <Real unit="m/s2" derivative="423"/>
    </ScalarVariable>
    <!-- 931 -->
    <ScalarVariable name="der(state.span[2].wdot[17])" valueReference="931" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[17]">
      <Real unit="m/s2" derivative="424"/>
    </ScalarVariable>
    <!-- 932 -->
    <ScalarVariable name="der(state.span[2].wdot[18])" valueReference="932" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[18]">
      <Real unit="m/s2" derivative="425"/>
    </ScalarVariable>
    <!-- 933 -->
    <ScalarVariable name="der(state.span[2].wdot[19])" valueReference="933" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[19]">
      <Real unit="m/s2" derivative="426"/>
    </ScalarVariable>
    <!-- 934 -->
    <ScalarVariable name="der(state.span[2].wdot[20])" valueReference="934" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[20]">
      <Real unit="m/s2" derivative="427"/>
    </ScalarVariable>
    <!-- 935 -->
    <ScalarVariable name="der(state.span[2].wdot[21])" valueReference="935" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[21]">
      <Real unit="m/s2" derivative="428"/>
    </ScalarVariable>
    <!-- 936 -->
    <ScalarVariable name="der(state.span[2].wdot[22])" valueReference="936" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[22]">
      <Real unit="m/s2" derivative="429"/>
    </ScalarVariable>
    <!-- 937 -->
    <ScalarVariable name="der(state.span[2].wdot[23])" valueReference="937" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[23]">
      <Real unit="m/s2" derivative="430"/>
    </ScalarVariable>
    <!-- 938 -->
    <ScalarVariable name="der(state.span[2].wdot[24])" valueReference="938" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[24]">
      <Real unit="m/s2" derivative="431"/>
    </ScalarVariable>
    <!-- 939 -->
    <ScalarVariable name="der(state.span[2].wdot[25])" valueReference="939" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[25]">
      <Real unit="m/s2" derivative="432"/>
    </ScalarVariable>
    <!-- 940 -->
    <ScalarVariable name="der(state.span[2].wdot[26])" valueReference="940" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[26]">
      <Real unit="m/s2" derivative="433"/>
    </ScalarVariable>
    <!-- 941 -->
    <ScalarVariable name="der(state.span[2].wdot[27])" valueReference="941" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[27]">
      <Real unit="m/s2" derivative="434"/>
    </ScalarVariable>
    <!-- 942 -->
    <ScalarVariable name="der(state.span[2].wdot[28])" valueReference="942" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[28]">
      <Real unit="m/s2" derivative="435"/>
    </ScalarVariable>
    <!-- 943 -->
    <ScalarVariable name="der(state.span[2].wdot[29])" valueReference="943" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[29]">
      <Real unit="m/s2" derivative="436"/>
    </ScalarVariable>
    <!-- 944 -->
    <ScalarVariable name="der(state.span[2].wdot[30])" valueReference="944" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[30]">
      <Real unit="m/s2" derivative="437"/>
    </ScalarVariable>
    <!-- 945 -->
    <ScalarVariable name="der(state.span[2].wdot[31])" valueReference="945" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[31]">
      <Real unit="m/s2" derivative="438"/>
    </ScalarVariable>
    <!-- 946 -->
    <ScalarVariable name="der(state.span[2].wdot[32])" valueReference="946" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[32]">
      <Real unit="m/s2" derivative="439"/>
    </ScalarVariable>
    <!-- 947 -->
    <ScalarVariable name="der(state.span[2].wdot[33])" valueReference="947" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[33]">
      <Real unit="m/s2" derivative="440"/>
    </ScalarVariable>
    <!-- 948 -->
    <ScalarVariable name="der(state.span[2].wdot[34])" valueReference="948" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[34]">
      <Real unit="m/s2" derivative="441"/>
    </ScalarVariable>
    <!-- 949 -->
    <ScalarVariable name="der(state.span[2].wdot[35])" valueReference="949" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[35]">
      <Real unit="m/s2" derivative="442"/>
    </ScalarVariable>
    <!-- 950 -->
    <ScalarVariable name="der(state.span[2].wdot[36])" valueReference="950" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[36]">
      <Real unit="m/s2" derivative="443"/>
    </ScalarVariable>
    <!-- 951 -->
    <ScalarVariable name="der(state.span[2].wdot[37])" valueReference="951" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[37]">
      <Real unit="m/s2" derivative="444"/>
    </ScalarVariable>
    <!-- 952 -->
    <ScalarVariable name="der(state.span[2].wdot[38])" valueReference="952" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[38]">
      <Real unit="m/s2" derivative="445"/>
    </ScalarVariable>
    <!-- 953 -->
    <ScalarVariable name="der(state.span[2].wdot[39])" valueReference="953" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[39]">
      <Real unit="m/s2" derivative="446"/>
    </ScalarVariable>
    <!-- 954 -->
    <ScalarVariable name="der(state.span[2].wdot[40])" valueReference="954" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[40]">
      <Real unit="m/s2" derivative="447"/>
    </ScalarVariable>
    <!-- 955 -->
    <ScalarVariable name="der(state.span[2].wdot[41])" valueReference="955" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[41]">
      <Real unit="m/s2" derivative="448"/>
    </ScalarVariable>
    <!-- 956 -->
    <ScalarVariable name="der(state.span[2].wdot[42])" valueReference="956" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[42]">
      <Real unit="m/s2" derivative="449"/>
    </ScalarVariable>
    <!-- 957 -->
    <ScalarVariable name="der(state.span[2].wdot[43])" valueReference="957" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[43]">
      <Real unit="m/s2" derivative="450"/>
    </ScalarVariable>
    <!-- 958 -->
    <ScalarVariable name="der(state.span[2].wdot[44])" valueReference="958" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[44]">
      <Real unit="m/s2" derivative="451"/>
    </ScalarVariable>
    <!-- 959 -->
    <ScalarVariable name="der(state.span[2].wdot[45])" valueReference="959" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[45]">
      <Real unit="m/s2" derivative="452"/>
    </ScalarVariable>
    <!-- 960 -->
    <ScalarVariable name="der(state.span[2].wdot[46])" valueReference="960" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[46]">
      <Real unit="m/s2" derivative="453"/>
    </ScalarVariable>
    <!-- 961 -->
    <ScalarVariable name="der(state.span[2].wdot[47])" valueReference="961" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[47]">
      <Real unit="m/s2" derivative="454"/>
    </ScalarVariable>
    <!-- 962 -->
    <ScalarVariable name="der(state.span[2].wdot[48])" valueReference="962" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[48]">
      <Real unit="m/s2" derivative="455"/>
    </ScalarVariable>
    <!-- 963 -->
    <ScalarVariable name="der(state.span[2].wdot[49])" valueReference="963" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[49]">
      <Real unit="m/s2" derivative="456"/>
    </ScalarVariable>
    <!-- 964 -->
    <ScalarVariable name="der(state.span[3].w[1])" valueReference="964" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[1]">
      <Real unit="m/s" derivative="457"/>
    </ScalarVariable>
    <!-- 965 -->
    <ScalarVariable name="der(state.span[3].w[2])" valueReference="965" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[2]">
      <Real unit="m/s" derivative="458"/>
    </ScalarVariable>
    <!-- 966 -->
    <ScalarVariable name="der(state.span[3].w[3])" valueReference="966" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[3]">
      <Real unit="m/s" derivative="459"/>
    </ScalarVariable>
    <!-- 967 -->
    <ScalarVariable name="der(state.span[3].w[4])" valueReference="967" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[4]">
      <Real unit="m/s" derivative="460"/>
    </ScalarVariable>
    <!-- 968 -->
    <ScalarVariable name="der(state.span[3].w[5])" valueReference="968" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[5]">
      <Real unit="m/s" derivative="461"/>
    </ScalarVariable>
    <!-- 969 -->
    <ScalarVariable name="der(state.span[3].w[6])" valueReference="969" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[6]">
      <Real unit="m/s" derivative="462"/>
    </ScalarVariable>
    <!-- 970 -->
    <ScalarVariable name="der(state.span[3].w[7])" valueReference="970" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[7]">
      <Real unit="m/s" derivative="463"/>
    </ScalarVariable>
    <!-- 971 -->
    <ScalarVariable name="der(state.span[3].w[8])" valueReference="971" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[8]">
      <Real unit="m/s" derivative="464"/>
    </ScalarVariable>
    <!-- 972 -->
    <ScalarVariable name="der(state.span[3].w[9])" valueReference="972" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[9]">
      <Real unit="m/s" derivative="465"/>
    </ScalarVariable>
    <!-- 973 -->
    <ScalarVariable name="der(state.span[3].w[10])" valueReference="973" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[10]">
      <Real unit="m/s" derivative="466"/>
    </ScalarVariable>
    <!-- 974 -->
    <ScalarVariable name="der(state.span[3].w[11])" valueReference="974" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[11]">
      <Real unit="m/s" derivative="467"/>
    </ScalarVariable>
    <!-- 975 -->
    <ScalarVariable name="der(state.span[3].w[12])" valueReference="975" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[12]">
      <Real unit="m/s" derivative="468"/>
    </ScalarVariable>
    <!-- 976 -->
    <ScalarVariable name="der(state.span[3].w[13])" valueReference="976" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[13]">
      <Real unit="m/s" derivative="469"/>
    </ScalarVariable>
    <!-- 977 -->
    <ScalarVariable name="der(state.span[3].w[14])" valueReference="977" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[14]">
      <Real unit="m/s" derivative="470"/>
    </ScalarVariable>
    <!-- 978 -->
    <ScalarVariable name="der(state.span[3].w[15])" valueReference="978" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[15]">
      <Real unit="m/s" derivative="471"/>
    </ScalarVariable>
    <!-- 979 -->
    <ScalarVariable name="der(state.span[3].w[16])" valueReference="979" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[16]">
      <Real unit="m/s" derivative="472"/>
    </ScalarVariable>
    <!-- 980 -->
    <ScalarVariable name="der(state.span[3].w[17])" valueReference="980" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[17]">
      <Real unit="m/s" derivative="473"/>
    </ScalarVariable>
    <!-- 981 -->
    <ScalarVariable name="der(state.span[3].w[18])" valueReference="981" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[18]">
      <Real unit="m/s" derivative="474"/>
    </ScalarVariable>
    <!-- 982 -->
    <ScalarVariable name="der(state.span[3].w[19])" valueReference="982" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[19]">
      <Real unit="m/s" derivative="475"/>
    </ScalarVariable>
    <!-- 983 -->
    <ScalarVariable name="der(state.span[3].w[20])" valueReference="983" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[20]">
      <Real unit="m/s" derivative="476"/>
    </ScalarVariable>
    <!-- 984 -->
    <ScalarVariable name="der(state.span[3].w[21])" valueReference="984" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[21]">
      <Real unit="m/s" derivative="477"/>
    </ScalarVariable>
    <!-- 985 -->
    <ScalarVariable name="der(state.span[3].w[22])" valueReference="985" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[22]">
      <Real unit="m/s" derivative="478"/>
    </ScalarVariable>
    <!-- 986 -->
    <ScalarVariable name="der(state.span[3].w[23])" valueReference="986" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[23]">
      <Real unit="m/s" derivative="479"/>
    </ScalarVariable>
    <!-- 987 -->
    <ScalarVariable name="der(state.span[3].w[24])" valueReference="987" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[24]">
      <Real unit="m/s" derivative="480"/>
    </ScalarVariable>
    <!-- 988 -->
    <ScalarVariable name="der(state.span[3].w[25])" valueReference="988" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[25]">
      <Real unit="m/s" derivative="481"/>
    </ScalarVariable>
    <!-- 989 -->
    <ScalarVariable name="der(state.span[3].w[26])" valueReference="989" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[26]">
      <Real unit="m/s" derivative="482"/>
    </ScalarVariable>
    <!-- 990 -->
    <ScalarVariable name="der(state.span[3].w[27])" valueReference="990" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[27]">
      <Real unit="m/s" derivative="483"/>
    </ScalarVariable>
    <!-- 991 -->
    <ScalarVariable name="der(state.span[3].w[28])" valueReference="991" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[28]">
      <Real unit="m/s" derivative="484"/>
    </ScalarVariable>
    <!-- 992 -->
    <ScalarVariable name="der(state.span[3].w[29])" valueReference="992" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[29]">
      <Real unit="m/s" derivative="485"/>
    </ScalarVariable>
    <!-- 993 -->
    <ScalarVariable name="der(state.span[3].w[30])" valueReference="993" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[30]">
      <Real unit="m/s" derivative="486"/>
    </ScalarVariable>
    <!-- 994 -->
    <ScalarVariable name="der(state.span[3].w[31])" valueReference="994" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[31]">
      <Real unit="m/s" derivative="487"/>
    </ScalarVariable>
    <!-- 995 -->
    <ScalarVariable name="der(state.span[3].w[32])" valueReference="995" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[32]">
      <Real unit="m/s" derivative="488"/>
    </ScalarVariable>
    <!-- 996 -->
    <ScalarVariable name="der(state.span[3].w[33])" valueReference="996" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[33]">
      <Real unit="m/s" derivative="489"/>
    </ScalarVariable>
    <!-- 997 -->
    <ScalarVariable name="der(state.span[3].w[34])" valueReference="997" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[34]">
      <Real unit="m/s" derivative="490"/>
    </ScalarVariable>
    <!-- 998 -->
    <ScalarVariable name="der(state.span[3].w[35])" valueReference="998" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[35]">
      <Real unit="m/s" derivative="491"/>
    </ScalarVariable>
    <!-- 999 -->
    <ScalarVariable name="der(state.span[3].w[36])" valueReference="999" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[36]">
      <Real unit="m/s" derivative="492"/>
    </ScalarVariable>
    <!-- 1000 -->
    <ScalarVariable name="der(state.span[3].w[37])" valueReference="1000" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[37]">
      <Real unit="m/s" derivative="493"/>
    </ScalarVariable>
    <!-- 1001 -->
    <ScalarVariable name="der(state.span[3].w[38])" valueReference="1001" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[38]">
      <Real unit="m/s" derivative="494"/>
    </ScalarVariable>
    <!-- 1002 -->
    <ScalarVariable name="der(state.span[3].w[39])" valueReference="1002" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[39]">
      <Real unit="m/s" derivative="495"/>
    </ScalarVariable>
    <!-- 1003 -->
    <ScalarVariable name="der(state.span[3].w[40])" valueReference="1003" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[40]">
      <Real unit="m/s" derivative="496"/>
    </ScalarVariable>
    <!-- 1004 -->
    <ScalarVariable name="der(state.span[3].w[41])" valueReference="1004" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[41]">
      <Real unit="m/s" derivative="497"/>
    </ScalarVariable>
    <!-- 1005 -->
    <ScalarVariable name="der(state.span[3].w[42])" valueReference="1005" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[42]">
      <Real unit="m/s" derivative="498"/>
    </ScalarVariable>
    <!-- 1006 -->
    <ScalarVariable name="der(state.span[3].w[43])" valueReference="1006" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[43]">
      <Real unit="m/s" derivative="499"/>
    </ScalarVariable>
    <!-- 1007 -->
    <ScalarVariable name="der(state.span[3].w[44])" valueReference="1007" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[44]">
      <Real unit="m/s" derivative="500"/>
    </ScalarVariable>
    <!-- 1008 -->
    <ScalarVariable name="der(state.span[3].w[45])" valueReference="1008" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[45]">
      <Real unit="m/s" derivative="501"/>
    </ScalarVariable>
    <!-- 1009 -->
    <ScalarVariable name="der(state.span[3].w[46])" valueReference="1009" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[46]">
      <Real unit="m/s" derivative="502"/>
    </ScalarVariable>
    <!-- 1010 -->
    <ScalarVariable name="der(state.span[3].w[47])" valueReference="1010" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[47]">
      <Real unit="m/s" derivative="503"/>
    </ScalarVariable>
    <!-- 1011 -->
    <ScalarVariable name="der(state.span[3].w[48])" valueReference="1011" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[48]">
      <Real unit="m/s" derivative="504"/>
    </ScalarVariable>
    <!-- 1012 -->
    <ScalarVariable name="der(state.span[3].w[49])" valueReference="1012" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[49]">
      <Real unit="m/s" derivative="505"/>
    </ScalarVariable>
    <!-- 1013 -->
    <ScalarVariable name="der(state.span[3].wdot[1])" valueReference="1013" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[1]">
      <Real unit="m/s2" derivative="506"/>
    </ScalarVariable>
    <!-- 1014 -->
    <ScalarVariable name="der(state.span[3].wdot[2])" valueReference="1014" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[2]">
      <Real unit="m/s2" derivative="507"/>
    </ScalarVariable>
    <!-- 1015 -->
    <ScalarVariable name="der(state.span[3].wdot[3])" valueReference="1015" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[3]">
      <Real unit="m/s2" derivative="508"/>
    </ScalarVariable>
    <!-- 1016 -->
    <ScalarVariable name="der(state.span[3].wdot[4])" valueReference="1016" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[4]">
      <Real unit="m/s2" derivative="509"/>
    </ScalarVariable>
    <!-- 1017 -->
    <ScalarVariable name="der(state.span[3].wdot[5])" valueReference="1017" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[5]">
      <Real unit="m/s2" derivative="510"/>
    </ScalarVariable>
    <!-- 1018 -->
    <ScalarVariable name="der(state.span[3].wdot[6])" valueReference="1018" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[6]">
      <Real unit="m/s2" derivative="511"/>
    </ScalarVariable>
    <!-- 1019 -->
    <ScalarVariable name="der(state.span[3].wdot[7])" valueReference="1019" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[7]">
      <Real unit="m/s2" derivative="512"/>
    </ScalarVariable>
    <!-- 1020 -->
    <ScalarVariable name="der(state.span[3].wdot[8])" valueReference="1020" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[8]">
      <Real unit="m/s2" derivative="513"/>
    </ScalarVariable>
    <!-- 1021 -->
    <ScalarVariable name="der(state.span[3].wdot[9])" valueReference="1021" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[9]">
      <Real unit="m/s2" derivative="514"/>
    </ScalarVariable>
    <!-- 1022 -->
    <ScalarVariable name="der(state.span[3].wdot[10])" valueReference="1022" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[10]">
      <Real unit="m/s2" derivative="515"/>
    </ScalarVariable>
    <!-- 1023 -->
    <ScalarVariable name="der(state.span[3].wdot[11])" valueReference="1023" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[11]">
      <Real unit="m/s2" derivative="516"/>
    </ScalarVariable>
    <!-- 1024 -->
    <ScalarVariable name="der(state.span[3].wdot[12])" valueReference="1024" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[12]">
      <Real unit="m/s2" derivative="517"/>
    </ScalarVariable>
    <!-- 1025 -->
    <ScalarVariable name="der(state.span[3].wdot[13])" valueReference="1025" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[13]">
      <Real unit="m/s2" derivative="518"/>
    </ScalarVariable>
    <!-- 1026 -->
    <ScalarVariable name="der(state.span[3].wdot[14])" valueReference="1026" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[14]">
      <Real unit="m/s2" derivative="519"/>
    </ScalarVariable>
    <!-- 1027 -->
    <ScalarVariable name="der(state.span[3].wdot[15])" valueReference="1027" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[15]">
      <Real unit="m/s2" derivative="520"/>
    </ScalarVariable>
    <!-- 1028 -->
    <ScalarVariable name="der(state.span[3].wdot[16])" valueReference="1028" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[16]">
      <Real unit="m/s2" derivative="521"/>
    </ScalarVariable>
    <!-- 1029 -->
    <ScalarVariable name="der(state.span[3].wdot[17])" valueReference="1029" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[17]">
      <Real unit="m/s2" derivative="522"/>
    </ScalarVariable>
    <!-- 1030 -->
    <ScalarVariable name="der(state.span[3].wdot[18])" valueReference="1030" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[18]">
      <Real unit="m/s2" derivative="523"/>
    </ScalarVariable>
    <!-- 1031 -->
    <ScalarVariable name="der(state.span[3].wdot[19])" valueReference="1031" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[19]">
      <Real unit="m/s2" derivative="524"/>
    </ScalarVariable>
    <!-- 1032 -->
    <ScalarVariable name="der(state.span[3].wdot[20])" valueReference="1032" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[20]">
      <Real unit="m/s2" derivative="525"/>
    </ScalarVariable>
    <!-- 1033 -->
    <ScalarVariable name="der(state.span[3].wdot[21])" valueReference="1033" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[21]">
      <Real unit="m/s2" derivative="526"/>
    </ScalarVariable>
    <!-- 1034 -->
    <ScalarVariable name="der(state.span[3].wdot[22])" valueReference="1034" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[22]">
      <Real unit="m/s2" derivative="527"/>
    </ScalarVariable>
    <!-- 1035 -->
    <ScalarVariable name="der(state.span[3].wdot[23])" valueReference="1035" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[23]">
      <Real unit="m/s2" derivative="528"/>
    </ScalarVariable>
    <!-- 1036 -->
    <ScalarVariable name="der(state.span[3].wdot[24])" valueReference="1036" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[24]">
      <Real unit="m/s2" derivative="529"/>
    </ScalarVariable>
    <!-- 1037 -->
    <ScalarVariable name="der(state.span[3].wdot[25])" valueReference="1037" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[25]">
      <Real unit="m/s2" derivative="530"/>
    </ScalarVariable>
    <!-- 1038 -->
    <ScalarVariable name="der(state.span[3].wdot[26])" valueReference="1038" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[26]">
      <Real unit="m/s2" derivative="531"/>
    </ScalarVariable>
    <!-- 1039 -->
    <ScalarVariable name="der(state.span[3].wdot[27])" valueReference="1039" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[27]">
      <Real unit="m/s2" derivative="532"/>
    </ScalarVariable>
    <!-- 1040 -->
    <ScalarVariable name="der(state.span[3].wdot[28])" valueReference="1040" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[28]">
      <Real unit="m/s2" derivative="533"/>
    </ScalarVariable>
    <!-- 1041 -->
    <ScalarVariable name="der(state.span[3].wdot[29])" valueReference="1041" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[29]">
      <Real unit="m/s2" derivative="534"/>
    </ScalarVariable>
    <!-- 1042 -->
    <ScalarVariable name="der(state.span[3].wdot[30])" valueReference="1042" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[30]">
      <Real unit="m/s2" derivative="535"/>
    </ScalarVariable>
    <!-- 1043 -->
    <ScalarVariable name="der(state.span[3].wdot[31])" valueReference="1043" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[31]">
      <Real unit="m/s2" derivative="536"/>
    </ScalarVariable>
    <!-- 1044 -->
    <ScalarVariable name="der(state.span[3].wdot[32])" valueReference="1044" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[32]">
      <Real unit="m/s2" derivative="537"/>
    </ScalarVariable>
    <!-- 1045 -->
    <ScalarVariable name="der(state.span[3].wdot[33])" valueReference="1045" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[33]">
      <Real unit="m/s2" derivative="538"/>
    </ScalarVariable>
    <!-- 1046 -->
    <ScalarVariable name="der(state.span[3].wdot[34])" valueReference="1046" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[34]">
      <Real unit="m/s2" derivative="539"/>
    </ScalarVariable>
    <!-- 1047 -->
    <ScalarVariable name="der(state.span[3].wdot[35])" valueReference="1047" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[35]">
      <Real unit="m/s2" derivative="540"/>
    </ScalarVariable>
    <!-- 1048 -->
    <ScalarVariable name="der(state.span[3].wdot[36])" valueReference="1048" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[36]">
      <Real unit="m/s2" derivative="541"/>
    </ScalarVariable>
    <!-- 1049 -->
    <ScalarVariable name="der(state.span[3].wdot[37])" valueReference="1049" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[37]">
      <Real unit="m/s2" derivative="542"/>
    </ScalarVariable>
    <!-- 1050 -->
    <ScalarVariable name="der(state.span[3].wdot[38])" valueReference="1050" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[38]">
      <Real unit="m/s2" derivative="543"/>
    </ScalarVariable>
    <!-- 1051 -->
    <ScalarVariable name="der(state.span[3].wdot[39])" valueReference="1051" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[39]">
      <Real unit="m/s2" derivative="544"/>
    </ScalarVariable>
    <!-- 1052 -->
    <ScalarVariable name="der(state.span[3].wdot[40])" valueReference="1052" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[40]">
      <Real unit="m/s2" derivative="545"/>
    </ScalarVariable>
    <!-- 1053 -->
    <ScalarVariable name="der(state.span[3].wdot[41])" valueReference="1053" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[41]">
      <Real unit="m/s2" derivative="546"/>
    </ScalarVariable>
    <!-- 1054 -->
    <ScalarVariable name="der(state.span[3].wdot[42])" valueReference="1054" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[42]">
      <Real unit="m/s2" derivative="547"/>
    </ScalarVariable>
    <!-- 1055 -->
    <ScalarVariable name="der(state.span[3].wdot[43])" valueReference="1055" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[43]">
      <Real unit="m/s2" derivative="548"/>
    </ScalarVariable>
    <!-- 1056 -->
    <ScalarVariable name="der(state.span[3].wdot[44])" valueReference="1056" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[44]">
      <Real unit="m/s2" derivative="549"/>
    </ScalarVariable>
    <!-- 1057 -->
    <ScalarVariable name="der(state.span[3].wdot[45])" valueReference="1057" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[45]">
      <Real unit="m/s2" derivative="550"/>
    </ScalarVariable>
    <!-- 1058 -->
    <ScalarVariable name="der(state.span[3].wdot[46])" valueReference="1058" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[46]">
      <Real unit="m/s2" derivative="551"/>
    </ScalarVariable>
    <!-- 1059 -->
    <ScalarVariable name="der(state.span[3].wdot[47])" valueReference="1059" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[47]">
      <Real unit="m/s2" derivative="552"/>
    </ScalarVariable>
    <!-- 1060 -->
    <ScalarVariable name="der(state.span[3].wdot[48])" valueReference="1060" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[48]">
      <Real unit="m/s2" derivative="553"/>
    </ScalarVariable>
    <!-- 1061 -->
    <ScalarVariable name="der(state.span[3].wdot[49])" valueReference="1061" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[49]">
      <Real unit="m/s2" derivative="554"/>
    </ScalarVariable>
    <!-- 1062 -->
    <ScalarVariable name="der(state.span[4].w[1])" valueReference="1062" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[1]">
      <Real unit="m/s" derivative="555"/>
    </ScalarVariable>
    <!-- 1063 -->
    <ScalarVariable name="der(state.span[4].w[2])" valueReference="1063" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[2]">
      <Real unit="m/s" derivative="556"/>
    </ScalarVariable>
    <!-- 1064 -->
    <ScalarVariable name="der(state.span[4].w[3])" valueReference="1064" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[3]">
      <Real unit="m/s" derivative="557"/>
    </ScalarVariable>
    <!-- 1065 -->
    <ScalarVariable name="der(state.span[4].w[4])" valueReference="1065" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[4]">
      <Real unit="m/s" derivative="558"/>
    </ScalarVariable>
    <!-- 1066 -->
    <ScalarVariable name="der(state.span[4].w[5])" valueReference="1066" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[5]">
      <Real unit="m/s" derivative="559"/>
    </ScalarVariable>
    <!-- 1067 -->
    <ScalarVariable name="der(state.span[4].w[6])" valueReference="1067" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[6]">
      <Real unit="m/s" derivative="560"/>
    </ScalarVariable>
    <!-- 1068 -->
    <ScalarVariable name="der(state.span[4].w[7])" valueReference="1068" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[7]">
      <Real unit="m/s" derivative="561"/>
    </ScalarVariable>
    <!-- 1069 -->
    <ScalarVariable name="der(state.span[4].w[8])" valueReference="1069" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[8]">
      <Real unit="m/s" derivative="562"/>
    </ScalarVariable>
    <!-- 1070 -->
    <ScalarVariable name="der(state.span[4].w[9])" valueReference="1070" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[9]">
      <Real unit="m/s" derivative="563"/>
    </ScalarVariable>
    <!-- 1071 -->
    <ScalarVariable name="der(state.span[4].w[10])" valueReference="1071" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[10]">
      <Real unit="m/s" derivative="564"/>
    </ScalarVariable>
    <!-- 1072 -->
    <ScalarVariable name="der(state.span[4].w[11])" valueReference="1072" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[11]">
      <Real unit="m/s" derivative="565"/>
    </ScalarVariable>
    <!-- 1073 -->
    <ScalarVariable name="der(state.span[4].w[12])" valueReference="1073" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[12]">
      <Real unit="m/s" derivative="566"/>
    </ScalarVariable>
    <!-- 1074 -->
    <ScalarVariable name="der(state.span[4].w[13])" valueReference="1074" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[13]">
      <Real unit="m/s" derivative="567"/>
    </ScalarVariable>
    <!-- 1075 -->
    <ScalarVariable name="der(state.span[4].w[14])" valueReference="1075" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[14]">
      <Real unit="m/s" derivative="568"/>
    </ScalarVariable>
    <!-- 1076 -->
    <ScalarVariable name="der(state.span[4].w[15])" valueReference="1076" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[15]">
      <Real unit="m/s" derivative="569"/>
    </ScalarVariable>
    <!-- 1077 -->
    <ScalarVariable name="der(state.span[4].w[16])" valueReference="1077" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[16]">
      <Real unit="m/s" derivative="570"/>
    </ScalarVariable>
    <!-- 1078 -->
    <ScalarVariable name="der(state.span[4].w[17])" valueReference="1078" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[17]">
      <Real unit="m/s" derivative="571"/>
    </ScalarVariable>
    <!-- 1079 -->
    <ScalarVariable name="der(state.span[4].w[18])" valueReference="1079" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[18]">
      <Real unit="m/s" derivative="572"/>
    </ScalarVariable>
    <!-- 1080 -->
    <ScalarVariable name="der(state.span[4].w[19])" valueReference="1080" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[19]">
      <Real unit="m/s" derivative="573"/>
    </ScalarVariable>
    <!-- 1081 -->
    <ScalarVariable name="der(state.span[4].w[20])" valueReference="1081" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[20]">
      <Real unit="m/s" derivative="574"/>
    </ScalarVariable>
    <!-- 1082 -->
    <ScalarVariable name="der(state.span[4].w[21])" valueReference="1082" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[21]">
      <Real unit="m/s" derivative="575"/>
    </ScalarVariable>
    <!-- 1083 -->
    <ScalarVariable name="der(state.span[4].w[22])" valueReference="1083" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[22]">
      <Real unit="m/s" derivative="576"/>
    </ScalarVariable>
    <!-- 1084 -->
    <ScalarVariable name="der(state.span[4].w[23])" valueReference="1084" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[23]">
      <Real unit="m/s" derivative="577"/>
    </ScalarVariable>
    <!-- 1085 -->
    <ScalarVariable name="der(state.span[4].w[24])" valueReference="1085" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[24]">
      <Real unit="m/s" derivative="578"/>
    </ScalarVariable>
    <!-- 1086 -->
    <ScalarVariable name="der(state.span[4].w[25])" valueReference="1086" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[25]">
      <Real unit="m/s" derivative="579"/>
    </ScalarVariable>
    <!-- 1087 -->
    <ScalarVariable name="der(state.span[4].w[26])" valueReference="1087" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[26]">
      <Real unit="m/s" derivative="580"/>
    </ScalarVariable>
    <!-- 1088 -->
    <ScalarVariable name="der(state.span[4].w[27])" valueReference="1088" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[27]">
      <Real unit="m/s" derivative="581"/>
    </ScalarVariable>
    <!-- 1089 -->
    <ScalarVariable name="der(state.span[4].w[28])" valueReference="1089" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[28]">
      <Real unit="m/s" derivative="582"/>
    </ScalarVariable>
    <!-- 1090 -->
    <ScalarVariable name="der(state.span[4].w[29])" valueReference="1090" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[29]">
      <Real unit="m/s" derivative="583"/>
    </ScalarVariable>
    <!-- 1091 -->
    <ScalarVariable name="der(state.span[4].w[30])" valueReference="1091" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[30]">
      <Real unit="m/s" derivative="584"/>
    </ScalarVariable>
    <!-- 1092 -->
    <ScalarVariable name="der(state.span[4].w[31])" valueReference="1092" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[31]">
      <Real unit="m/s" derivative="585"/>
    </ScalarVariable>
    <!-- 1093 -->
    <ScalarVariable name="der(state.span[4].w[32])" valueReference="1093" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[32]">
      <Real unit="m/s" derivative="586"/>
    </ScalarVariable>
    <!-- 1094 -->
    <ScalarVariable name="der(state.span[4].w[33])" valueReference="1094" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[33]">
      <Real unit="m/s" derivative="587"/>
    </ScalarVariable>
    <!-- 1095 -->
    <ScalarVariable name="der(state.span[4].w[34])" valueReference="1095" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[34]">
      <Real unit="m/s" derivative="588"/>
    </ScalarVariable>
    <!-- 1096 -->
    <ScalarVariable name="der(state.span[4].w[35])" valueReference="1096" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[35]">
      <Real unit="m/s" derivative="589"/>
    </ScalarVariable>
    <!-- 1097 -->
    <ScalarVariable name="der(state.span[4].w[36])" valueReference="1097" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[36]">
      <Real unit="m/s" derivative="590"/>
    </ScalarVariable>
    <!-- 1098 -->
    <ScalarVariable name="der(state.span[4].w[37])" valueReference="1098" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[37]">
      <Real unit="m/s" derivative="591"/>
    </ScalarVariable>
    <!-- 1099 -->
    <ScalarVariable name="der(state.span[4].w[38])" valueReference="1099" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[38]">
      <Real unit="m/s" derivative="592"/>
    </ScalarVariable>
    <!-- 1100 -->
    <ScalarVariable name="der(state.span[4].w[39])" valueReference="1100" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[39]">
      <Real unit="m/s" derivative="593"/>
    </ScalarVariable>
    <!-- 1101 -->
    <ScalarVariable name="der(state.span[4].w[40])" valueReference="1101" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[40]">
      <Real unit="m/s" derivative="594"/>
    </ScalarVariable>
    <!-- 1102 -->
    <ScalarVariable name="der(state.span[4].w[41])" valueReference="1102" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[41]">
      <Real unit="m/s" derivative="595"/>
    </ScalarVariable>
    <!-- 1103 -->
    <ScalarVariable name="der(state.span[4].w[42])" valueReference="1103" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[42]">
      <Real unit="m/s" derivative="596"/>
    </ScalarVariable>
    <!-- 1104 -->
    <ScalarVariable name="der(state.span[4].w[43])" valueReference="1104" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[43]">
      <Real unit="m/s" derivative="597"/>
    </ScalarVariable>
    <!-- 1105 -->
    <ScalarVariable name="der(state.span[4].w[44])" valueReference="1105" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[44]">
      <Real unit="m/s" derivative="598"/>
    </ScalarVariable>
    <!-- 1106 -->
    <ScalarVariable name="der(state.span[4].w[45])" valueReference="1106" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[45]">
      <Real unit="m/s" derivative="599"/>
    </ScalarVariable>
    <!-- 1107 -->
    <ScalarVariable name="der(state.span[4].w[46])" valueReference="1107" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[46]">
      <Real unit="m/s" derivative="600"/>
    </ScalarVariable>
    <!-- 1108 -->
    <ScalarVariable name="der(state.span[4].w[47])" valueReference="1108" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[47]">
      <Real unit="m/s" derivative="601"/>
    </ScalarVariable>
    <!-- 1109 -->
    <ScalarVariable name="der(state.span[4].w[48])" valueReference="1109" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[48]">
      <Real unit="m/s" derivative="602"/>
    </ScalarVariable>
    <!-- 1110 -->
    <ScalarVariable name="der(state.span[4].w[49])" valueReference="1110" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[49]">
      <Real unit="m/s" derivative="603"/>
    </ScalarVariable>
    <!-- 1111 -->
    <ScalarVariable name="der(state.span[4].wdot[1])" valueReference="1111" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[1]">
      <Real unit="m/s2" derivative="604"/>
    </ScalarVariable>
    <!-- 1112 -->
    <ScalarVariable name="der(state.span[4].wdot[2])" valueReference="1112" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[2]">
      <Real unit="m/s2" derivative="605"/>
    </ScalarVariable>
    <!-- 1113 -->
    <ScalarVariable name="der(state.span[4].wdot[3])" valueReference="1113" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[3]">
      <Real unit="m/s2" derivative="606"/>
    </ScalarVariable>
    <!-- 1114 -->
    <ScalarVariable name="der(state.span[4].wdot[4])" valueReference="1114" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[4]">
      <Real unit="m/s2" derivative="607"/>
    </ScalarVariable>
    <!-- 1115 -->
    <ScalarVariable name="der(state.span[4].wdot[5])" valueReference="1115" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[5]">
      <Real unit="m/s2" derivative="608"/>
    </ScalarVariable>
    <!-- 1116 -->
    <ScalarVariable name="der(state.span[4].wdot[6])" valueReference="1116" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[6]">
      <Real unit="m/s2" derivative="609"/>
    </ScalarVariable>
    <!-- 1117 -->
    <ScalarVariable name="der(state.span[4].wdot[7])" valueReference="1117" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[7]">
      <Real unit="m/s2" derivative="610"/>
    </ScalarVariable>
    <!-- 1118 -->
    <ScalarVariable name="der(state.span[4].wdot[8])" valueReference="1118" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[8]">
      <Real unit="m/s2" derivative="611"/>
    </ScalarVariable>
    <!-- 1119 -->
    <ScalarVariable name="der(state.span[4].wdot[9])" valueReference="1119" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[9]">
      <Real unit="m/s2" derivative="612"/>
    </ScalarVariable>
    <!-- 1120 -->
    <ScalarVariable name="der(state.span[4].wdot[10])" valueReference="1120" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[10]">
      <Real unit="m/s2" derivative="613"/>
    </ScalarVariable>
    <!-- 1121 -->
    <ScalarVariable name="der(state.span[4].wdot[11])" valueReference="1121" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[11]">
      <Real unit="m/s2" derivative="614"/>
    </ScalarVariable>
    <!-- 1122 -->
    <ScalarVariable name="der(state.span[4].wdot[12])" valueReference="1122" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[12]">
      <Real unit="m/s2" derivative="615"/>
    </ScalarVariable>
    <!-- 1123 -->
    <ScalarVariable name="der(state.span[4].wdot[13])" valueReference="1123" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[13]">
      <Real unit="m/s2" derivative="616"/>
    </ScalarVariable>
    <!-- 1124 -->
    <ScalarVariable name="der(state.span[4].wdot[14])" valueReference="1124" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[14]">
      <Real unit="m/s2" derivative="617"/>
    </ScalarVariable>
    <!-- 1125 -->
    <ScalarVariable name="der(state.span[4].wdot[15])" valueReference="1125" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[15]">
      <Real unit="m/s2" derivative="618"/>
    </ScalarVariable>
    <!-- 1126 -->
    <ScalarVariable name="der(state.span[4].wdot[16])" valueReference="1126" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[16]">
      <Real unit="m/s2" derivative="619"/>
    </ScalarVariable>
    <!-- 1127 -->
    <ScalarVariable name="der(state.span[4].wdot[17])" valueReference="1127" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[17]">
      <Real unit="m/s2" derivative="620"/>
    </ScalarVariable>
    <!-- 1128 -->
    <ScalarVariable name="der(state.span[4].wdot[18])" valueReference="1128" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[18]">
      <Real unit="m/s2" derivative="621"/>
    </ScalarVariable>
    <!-- 1129 -->
    <ScalarVariable name="der(state.span[4].wdot[19])" valueReference="1129" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[19]">
      <Real unit="m/s2" derivative="622"/>
    </ScalarVariable>
    <!-- 1130 -->
    <ScalarVariable name="der(state.span[4].wdot[20])" valueReference="1130" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[20]">
      <Real unit="m/s2" derivative="623"/>
    </ScalarVariable>
    <!-- 1131 -->
    <ScalarVariable name="der(state.span[4].wdot[21])" valueReference="1131" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[21]">
      <Real unit="m/s2" derivative="624"/>
    </ScalarVariable>
    <!-- 1132 -->
    <ScalarVariable name="der(state.span[4].wdot[22])" valueReference="1132" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[22]">
      <Real unit="m/s2" derivative="625"/>
    </ScalarVariable>
    <!-- 1133 -->
    <ScalarVariable name="der(state.span[4].wdot[23])" valueReference="1133" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[23]">
      <Real unit="m/s2" derivative="626"/>
    </ScalarVariable>
    <!-- 1134 -->
    <ScalarVariable name="der(state.span[4].wdot[24])" valueReference="1134" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[24]">
      <Real unit="m/s2" derivative="627"/>
    </ScalarVariable>
    <!-- 1135 -->
    <ScalarVariable name="der(state.span[4].wdot[25])" valueReference="1135" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[25]">
      <Real unit="m/s2" derivative="628"/>
    </ScalarVariable>
    <!-- 1136 -->
    <ScalarVariable name="der(state.span[4].wdot[26])" valueReference="1136" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[26]">
      <Real unit="m/s2" derivative="629"/>
    </ScalarVariable>
    <!-- 1137 -->
    <ScalarVariable name="der(state.span[4].wdot[27])" valueReference="1137" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[27]">
      <Real unit="m/s2" derivative="630"/>
    </ScalarVariable>
    <!-- 1138 -->
    <ScalarVariable name="der(state.span[4].wdot[28])" valueReference="1138" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[28]">
      <Real unit="m/s2" derivative="631"/>
    </ScalarVariable>
    <!-- 1139 -->
    <ScalarVariable name="der(state.span[4].wdot[29])" valueReference="1139" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[29]">
      <Real unit="m/s2" derivative="632"/>
    </ScalarVariable>
    <!-- 1140 -->
    <ScalarVariable name="der(state.span[4].wdot[30])" valueReference="1140" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[30]">
      <Real unit="m/s2" derivative="633"/>
    </ScalarVariable>
    <!-- 1141 -->
    <ScalarVariable name="der(state.span[4].wdot[31])" valueReference="1141" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[31]">
      <Real unit="m/s2" derivative="634"/>
    </ScalarVariable>
    <!-- 1142 -->
    <ScalarVariable name="der(state.span[4].wdot[32])" valueReference="1142" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[32]">
      <Real unit="m/s2" derivative="635"/>
    </ScalarVariable>
    <!-- 1143 -->
    <ScalarVariable name="der(state.span[4].wdot[33])" valueReference="1143" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[33]">
      <Real unit="m/s2" derivative="636"/>
    </ScalarVariable>
    <!-- 1144 -->
    <ScalarVariable name="der(state.span[4].wdot[34])" valueReference="1144" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[34]">
      <Real unit="m/s2" derivative="637"/>
    </ScalarVariable>
    <!-- 1145 -->
    <ScalarVariable name="der(state.span[4].wdot[35])" valueReference="1145" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[35]">
      <Real unit="m/s2" derivative="638"/>
    </ScalarVariable>
    <!-- 1146 -->
    <ScalarVariable name="der(state.span[4].wdot[36])" valueReference="1146" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[36]">
      <Real unit="m/s2" derivative="639"/>
    </ScalarVariable>
    <!-- 1147 -->
    <ScalarVariable name="der(state.span[4].wdot[37])" valueReference="1147" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[37]">
      <Real unit="m/s2" derivative="640"/>
    </ScalarVariable>
    <!-- 1148 -->
    <ScalarVariable name="der(state.span[4].wdot[38])" valueReference="1148" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[38]">
      <Real unit="m/s2" derivative="641"/>
    </ScalarVariable>
    <!-- 1149 -->
    <ScalarVariable name="der(state.span[4].wdot[39])" valueReference="1149" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[39]">
      <Real unit="m/s2" derivative="642"/>
    </ScalarVariable>
    <!-- 1150 -->
    <ScalarVariable name="der(state.span[4].wdot[40])" valueReference="1150" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[40]">
      <Real unit="m/s2" derivative="643"/>
    </ScalarVariable>
    <!-- 1151 -->
    <ScalarVariable name="der(state.span[4].wdot[41])" valueReference="1151" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[41]">
      <Real unit="m/s2" derivative="644"/>
    </ScalarVariable>
    <!-- 1152 -->
    <ScalarVariable name="der(state.span[4].wdot[42])" valueReference="1152" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[42]">
      <Real unit="m/s2" derivative="645"/>
    </ScalarVariable>
    <!-- 1153 -->
    <ScalarVariable name="der(state.span[4].wdot[43])" valueReference="1153" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[43]">
      <Real unit="m/s2" derivative="646"/>
    </ScalarVariable>
    <!-- 1154 -->
    <ScalarVariable name="der(state.span[4].wdot[44])" valueReference="1154" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[44]">
      <Real unit="m/s2" derivative="647"/>
    </ScalarVariable>
    <!-- 1155 -->
    <ScalarVariable name="der(state.span[4].wdot[45])" valueReference="1155" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[45]">
      <Real unit="m/s2" derivative="648"/>
    </ScalarVariable>
    <!-- 1156 -->
    <ScalarVariable name="der(state.span[4].wdot[46])" valueReference="1156" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[46]">
      <Real unit="m/s2" derivative="649"/>
    </ScalarVariable>
    <!-- 1157 -->
    <ScalarVariable name="der(state.span[4].wdot[47])" valueReference="1157" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[47]">
      <Real unit="m/s2" derivative="650"/>
    </ScalarVariable>
    <!-- 1158 -->
    <ScalarVariable name="der(state.span[4].wdot[48])" valueReference="1158" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[48]">
      <Real unit="m/s2" derivative="651"/>
    </ScalarVariable>
    <!-- 1159 -->
    <ScalarVariable name="der(state.span[4].wdot[49])" valueReference="1159" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[49]">
      <Real unit="m/s2" derivative="652"/>
    </ScalarVariable>
    <!-- 1160 -->
    <ScalarVariable name="der(state.span[5].w[1])" valueReference="1160" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[1]">
      <Real unit="m/s" derivative="653"/>
    </ScalarVariable>
    <!-- 1161 -->
    <ScalarVariable name="der(state.span[5].w[2])" valueReference="1161" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[2]">
      <Real unit="m/s" derivative="654"/>
    </ScalarVariable>
    <!-- 1162 -->
    <ScalarVariable name="der(state.span[5].w[3])" valueReference="1162" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[3]">
      <Real unit="m/s" derivative="655"/>
    </ScalarVariable>
    <!-- 1163 -->
    <ScalarVariable name="der(state.span[5].w[4])" valueReference="1163" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[4]">
      <Real unit="m/s" derivative="656"/>
    </ScalarVariable>
    <!-- 1164 -->
    <ScalarVariable name="der(state.span[5].w[5])" valueReference="1164" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[5]">
      <Real unit="m/s" derivative="657"/>
    </ScalarVariable>
    <!-- 1165 -->
    <ScalarVariable name="der(state.span[5].w[6])" valueReference="1165" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[6]">
      <Real unit="m/s" derivative="658"/>
    </ScalarVariable>
    <!-- 1166 -->
    <ScalarVariable name="der(state.span[5].w[7])" valueReference="1166" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[7]">
      <Real unit="m/s" derivative="659"/>
    </ScalarVariable>
    <!-- 1167 -->
    <ScalarVariable name="der(state.span[5].w[8])" valueReference="1167" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[8]">
      <Real unit="m/s" derivative="660"/>
    </ScalarVariable>
    <!-- 1168 -->
    <ScalarVariable name="der(state.span[5].w[9])" valueReference="1168" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[9]">
      <Real unit="m/s" derivative="661"/>
    </ScalarVariable>
    <!-- 1169 -->
    <ScalarVariable name="der(state.span[5].w[10])" valueReference="1169" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[10]">
      <Real unit="m/s" derivative="662"/>
    </ScalarVariable>
    <!-- 1170 -->
    <ScalarVariable name="der(state.span[5].w[11])" valueReference="1170" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[11]">
      <Real unit="m/s" derivative="663"/>
    </ScalarVariable>
    <!-- 1171 -->
    <ScalarVariable name="der(state.span[5].w[12])" valueReference="1171" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[12]">
      <Real unit="m/s" derivative="664"/>
    </ScalarVariable>
    <!-- 1172 -->
    <ScalarVariable name="der(state.span[5].w[13])" valueReference="1172" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[13]">
      <Real unit="m/s" derivative="665"/>
    </ScalarVariable>
    <!-- 1173 -->
    <ScalarVariable name="der(state.span[5].w[14])" valueReference="1173" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[14]">
      <Real unit="m/s" derivative="666"/>
    </ScalarVariable>
    <!-- 1174 -->
    <ScalarVariable name="der(state.span[5].w[15])" valueReference="1174" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[15]">
      <Real unit="m/s" derivative="667"/>
    </ScalarVariable>
    <!-- 1175 -->
    <ScalarVariable name="der(state.span[5].w[16])" valueReference="1175" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[16]">
      <Real unit="m/s" derivative="668"/>
    </ScalarVariable>
    <!-- 1176 -->
    <ScalarVariable name="der(state.span[5].w[17])" valueReference="1176" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[17]">
      <Real unit="m/s" derivative="669"/>
    </ScalarVariable>
    <!-- 1177 -->
    <ScalarVariable name="der(state.span[5].w[18])" valueReference="1177" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[18]">
      <Real unit="m/s" derivative="670"/>
    </ScalarVariable>
    <!-- 1178 -->
    <ScalarVariable name="der(state.span[5].w[19])" valueReference="1178" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[19]">
      <Real unit="m/s" derivative="671"/>
    </ScalarVariable>
    <!-- 1179 -->
    <ScalarVariable name="der(state.span[5].w[20])" valueReference="1179" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[20]">
      <Real unit="m/s" derivative="672"/>
    </ScalarVariable>
    <!-- 1180 -->
    <ScalarVariable name="der(state.span[5].w[21])" valueReference="1180" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[21]">
      <Real unit="m/s" derivative="673"/>
    </ScalarVariable>
    <!-- 1181 -->
    <ScalarVariable name="der(state.span[5].w[22])" valueReference="1181" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[22]">
      <Real unit="m/s" derivative="674"/>
    </ScalarVariable>
    <!-- 1182 -->
    <ScalarVariable name="der(state.span[5].w[23])" valueReference="1182" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[23]">
      <Real unit="m/s" derivative="675"/>
    </ScalarVariable>
    <!-- 1183 -->
    <ScalarVariable name="der(state.span[5].w[24])" valueReference="1183" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[24]">
      <Real unit="m/s" derivative="676"/>
    </ScalarVariable>
    <!-- 1184 -->
    <ScalarVariable name="der(state.span[5].w[25])" valueReference="1184" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[25]">
      <Real unit="m/s" derivative="677"/>
    </ScalarVariable>
    <!-- 1185 -->
    <ScalarVariable name="der(state.span[5].w[26])" valueReference="1185" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[26]">
      <Real unit="m/s" derivative="678"/>
    </ScalarVariable>
    <!-- 1186 -->
    <ScalarVariable name="der(state.span[5].w[27])" valueReference="1186" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[27]">
      <Real unit="m/s" derivative="679"/>
    </ScalarVariable>
    <!-- 1187 -->
    <ScalarVariable name="der(state.span[5].w[28])" valueReference="1187" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[28]">
      <Real unit="m/s" derivative="680"/>
    </ScalarVariable>
    <!-- 1188 -->
    <ScalarVariable name="der(state.span[5].w[29])" valueReference="1188" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[29]">
      <Real unit="m/s" derivative="681"/>
    </ScalarVariable>
    <!-- 1189 -->
    <ScalarVariable name="der(state.span[5].w[30])" valueReference="1189" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[30]">
      <Real unit="m/s" derivative="682"/>
    </ScalarVariable>
    <!-- 1190 -->
    <ScalarVariable name="der(state.span[5].w[31])" valueReference="1190" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[31]">
      <Real unit="m/s" derivative="683"/>
    </ScalarVariable>
    <!-- 1191 -->
    <ScalarVariable name="der(state.span[5].w[32])" valueReference="1191" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[32]">
      <Real unit="m/s" derivative="684"/>
    </ScalarVariable>
    <!-- 1192 -->
    <ScalarVariable name="der(state.span[5].w[33])" valueReference="1192" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[33]">
      <Real unit="m/s" derivative="685"/>
    </ScalarVariable>
    <!-- 1193 -->
    <ScalarVariable name="der(state.span[5].w[34])" valueReference="1193" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[34]">
      <Real unit="m/s" derivative="686"/>
    </ScalarVariable>
    <!-- 1194 -->
    <ScalarVariable name="der(state.span[5].w[35])" valueReference="1194" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[35]">
      <Real unit="m/s" derivative="687"/>
    </ScalarVariable>
    <!-- 1195 -->
    <ScalarVariable name="der(state.span[5].w[36])" valueReference="1195" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[36]">
      <Real unit="m/s" derivative="688"/>
    </ScalarVariable>
    <!-- 1196 -->
    <ScalarVariable name="der(state.span[5].w[37])" valueReference="1196" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[37]">
      <Real unit="m/s" derivative="689"/>
    </ScalarVariable>
    <!-- 1197 -->
    <ScalarVariable name="der(state.span[5].w[38])" valueReference="1197" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[38]">
      <Real unit="m/s" derivative="690"/>
    </ScalarVariable>
    <!-- 1198 -->
    <ScalarVariable name="der(state.span[5].w[39])" valueReference="1198" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[39]">
      <Real unit="m/s" derivative="691"/>
    </ScalarVariable>
    <!-- 1199 -->
    <ScalarVariable name="der(state.span[5].w[40])" valueReference="1199" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[40]">
      <Real unit="m/s" derivative="692"/>
    </ScalarVariable>
    <!-- 1200 -->
    <ScalarVariable name="der(state.span[5].w[41])" valueReference="1200" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[41]">
      <Real unit="m/s" derivative="693"/>
    </ScalarVariable>
    <!-- 1201 -->
    <ScalarVariable name="der(state.span[5].w[42])" valueReference="1201" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[42]">
      <Real unit="m/s" derivative="694"/>
    </ScalarVariable>
    <!-- 1202 -->
    <ScalarVariable name="der(state.span[5].w[43])" valueReference="1202" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[43]">
      <Real unit="m/s" derivative="695"/>
    </ScalarVariable>
    <!-- 1203 -->
    <ScalarVariable name="der(state.span[5].w[44])" valueReference="1203" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[44]">
      <Real unit="m/s" derivative="696"/>
    </ScalarVariable>
    <!-- 1204 -->
    <ScalarVariable name="der(state.span[5].w[45])" valueReference="1204" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[45]">
      <Real unit="m/s" derivative="697"/>
    </ScalarVariable>
    <!-- 1205 -->
    <ScalarVariable name="der(state.span[5].w[46])" valueReference="1205" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[46]">
      <Real unit="m/s" derivative="698"/>
    </ScalarVariable>
    <!-- 1206 -->
    <ScalarVariable name="der(state.span[5].w[47])" valueReference="1206" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[47]">
      <Real unit="m/s" derivative="699"/>
    </ScalarVariable>
    <!-- 1207 -->
    <ScalarVariable name="der(state.span[5].w[48])" valueReference="1207" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[48]">
      <Real unit="m/s" derivative="700"/>
    </ScalarVariable>
    <!-- 1208 -->
    <ScalarVariable name="der(state.span[5].w[49])" valueReference="1208" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].w[49]">
      <Real unit="m/s" derivative="701"/>
    </ScalarVariable>
    <!-- 1209 -->
    <ScalarVariable name="der(state.span[5].wdot[1])" valueReference="1209" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[1]">
      <Real unit="m/s2" derivative="702"/>
    </ScalarVariable>
    <!-- 1210 -->
    <ScalarVariable name="der(state.span[5].wdot[2])" valueReference="1210" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[2]">
      <Real unit="m/s2" derivative="703"/>
    </ScalarVariable>
    <!-- 1211 -->
    <ScalarVariable name="der(state.span[5].wdot[3])" valueReference="1211" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[3]">
      <Real unit="m/s2" derivative="704"/>
    </ScalarVariable>
    <!-- 1212 -->
    <ScalarVariable name="der(state.span[5].wdot[4])" valueReference="1212" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[4]">
      <Real unit="m/s2" derivative="705"/>
    </ScalarVariable>
    <!-- 1213 -->
    <ScalarVariable name="der(state.span[5].wdot[5])" valueReference="1213" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[5]">
      <Real unit="m/s2" derivative="706"/>
    </ScalarVariable>
    <!-- 1214 -->
    <ScalarVariable name="der(state.span[5].wdot[6])" valueReference="1214" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[6]">
      <Real unit="m/s2" derivative="707"/>
    </ScalarVariable>
    <!-- 1215 -->
    <ScalarVariable name="der(state.span[5].wdot[7])" valueReference="1215" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[7]">
      <Real unit="m/s2" derivative="708"/>
    </ScalarVariable>
    <!-- 1216 -->
    <ScalarVariable name="der(state.span[5].wdot[8])" valueReference="1216" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[8]">
      <Real unit="m/s2" derivative="709"/>
    </ScalarVariable>
    <!-- 1217 -->
    <ScalarVariable name="der(state.span[5].wdot[9])" valueReference="1217" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[9]">
      <Real unit="m/s2" derivative="710"/>
    </ScalarVariable>
    <!-- 1218 -->
    <ScalarVariable name="der(state.span[5].wdot[10])" valueReference="1218" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[10]">
      <Real unit="m/s2" derivative="711"/>
    </ScalarVariable>
    <!-- 1219 -->
    <ScalarVariable name="der(state.span[5].wdot[11])" valueReference="1219" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[11]">
      <Real unit="m/s2" derivative="712"/>
    </ScalarVariable>
    <!-- 1220 -->
    <ScalarVariable name="der(state.span[5].wdot[12])" valueReference="1220" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[12]">
      <Real unit="m/s2" derivative="713"/>
    </ScalarVariable>
    <!-- 1221 -->
    <ScalarVariable name="der(state.span[5].wdot[13])" valueReference="1221" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[13]">
      <Real unit="m/s2" derivative="714"/>
    </ScalarVariable>
    <!-- 1222 -->
    <ScalarVariable name="der(state.span[5].wdot[14])" valueReference="1222" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[14]">
      <Real unit="m/s2" derivative="715"/>
    </ScalarVariable>
    <!-- 1223 -->
    <ScalarVariable name="der(state.span[5].wdot[15])" valueReference="1223" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[15]">
      <Real unit="m/s2" derivative="716"/>
    </ScalarVariable>
    <!-- 1224 -->
    <ScalarVariable name="der(state.span[5].wdot[16])" valueReference="1224" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[16]">
      <Real unit="m/s2" derivative="717"/>
    </ScalarVariable>
    <!-- 1225 -->
    <ScalarVariable name="der(state.span[5].wdot[17])" valueReference="1225" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[17]">
      <Real unit="m/s2" derivative="718"/>
    </ScalarVariable>
    <!-- 1226 -->
    <ScalarVariable name="der(state.span[5].wdot[18])" valueReference="1226" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[18]">
      <Real unit="m/s2" derivative="719"/>
    </ScalarVariable>
    <!-- 1227 -->
    <ScalarVariable name="der(state.span[5].wdot[19])" valueReference="1227" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[19]">
      <Real unit="m/s2" derivative="720"/>
    </ScalarVariable>
    <!-- 1228 -->
    <ScalarVariable name="der(state.span[5].wdot[20])" valueReference="1228" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[20]">
      <Real unit="m/s2" derivative="721"/>
    </ScalarVariable>
    <!-- 1229 -->
    <ScalarVariable name="der(state.span[5].wdot[21])" valueReference="1229" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[21]">
      <Real unit="m/s2" derivative="722"/>
    </ScalarVariable>
    <!-- 1230 -->
    <ScalarVariable name="der(state.span[5].wdot[22])" valueReference="1230" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[22]">
      <Real unit="m/s2" derivative="723"/>
    </ScalarVariable>
    <!-- 1231 -->
    <ScalarVariable name="der(state.span[5].wdot[23])" valueReference="1231" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[23]">
      <Real unit="m/s2" derivative="724"/>
    </ScalarVariable>
    <!-- 1232 -->
    <ScalarVariable name="der(state.span[5].wdot[24])" valueReference="1232" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[24]">
      <Real unit="m/s2" derivative="725"/>
    </ScalarVariable>
    <!-- 1233 -->
    <ScalarVariable name="der(state.span[5].wdot[25])" valueReference="1233" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[25]">
      <Real unit="m/s2" derivative="726"/>
    </ScalarVariable>
    <!-- 1234 -->
    <ScalarVariable name="der(state.span[5].wdot[26])" valueReference="1234" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[26]">
      <Real unit="m/s2" derivative="727"/>
    </ScalarVariable>
    <!-- 1235 -->
    <ScalarVariable name="der(state.span[5].wdot[27])" valueReference="1235" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[27]">
      <Real unit="m/s2" derivative="728"/>
    </ScalarVariable>
    <!-- 1236 -->
    <ScalarVariable name="der(state.span[5].wdot[28])" valueReference="1236" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[28]">
      <Real unit="m/s2" derivative="729"/>
    </ScalarVariable>
    <!-- 1237 -->
    <ScalarVariable name="der(state.span[5].wdot[29])" valueReference="1237" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[29]">
      <Real unit="m/s2" derivative="730"/>
    </ScalarVariable>
    <!-- 1238 -->
    <ScalarVariable name="der(state.span[5].wdot[30])" valueReference="1238" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[30]">
      <Real unit="m/s2" derivative="731"/>
    </ScalarVariable>
    <!-- 1239 -->
    <ScalarVariable name="der(state.span[5].wdot[31])" valueReference="1239" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[31]">
      <Real unit="m/s2" derivative="732"/>
    </ScalarVariable>
    <!-- 1240 -->
    <ScalarVariable name="der(state.span[5].wdot[32])" valueReference="1240" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[32]">
      <Real unit="m/s2" derivative="733"/>
    </ScalarVariable>
    <!-- 1241 -->
    <ScalarVariable name="der(state.span[5].wdot[33])" valueReference="1241" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[33]">
      <Real unit="m/s2" derivative="734"/>
    </ScalarVariable>
    <!-- 1242 -->
    <ScalarVariable name="der(state.span[5].wdot[34])" valueReference="1242" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[34]">
      <Real unit="m/s2" derivative="735"/>
    </ScalarVariable>
    <!-- 1243 -->
    <ScalarVariable name="der(state.span[5].wdot[35])" valueReference="1243" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[35]">
      <Real unit="m/s2" derivative="736"/>
    </ScalarVariable>
    <!-- 1244 -->
    <ScalarVariable name="der(state.span[5].wdot[36])" valueReference="1244" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[36]">
      <Real unit="m/s2" derivative="737"/>
    </ScalarVariable>
    <!-- 1245 -->
    <ScalarVariable name="der(state.span[5].wdot[37])" valueReference="1245" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[37]">
      <Real unit="m/s2" derivative="738"/>
    </ScalarVariable>
    <!-- 1246 -->
    <ScalarVariable name="der(state.span[5].wdot[38])" valueReference="1246" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[38]">
      <Real unit="m/s2" derivative="739"/>
    </ScalarVariable>
    <!-- 1247 -->
    <ScalarVariable name="der(state.span[5].wdot[39])" valueReference="1247" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[39]">
      <Real unit="m/s2" derivative="740"/>
    </ScalarVariable>
    <!-- 1248 -->
    <ScalarVariable name="der(state.span[5].wdot[40])" valueReference="1248" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[40]">
      <Real unit="m/s2" derivative="741"/>
    </ScalarVariable>
    <!-- 1249 -->
    <ScalarVariable name="der(state.span[5].wdot[41])" valueReference="1249" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[41]">
      <Real unit="m/s2" derivative="742"/>
    </ScalarVariable>
    <!-- 1250 -->
    <ScalarVariable name="der(state.span[5].wdot[42])" valueReference="1250" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[42]">
      <Real unit="m/s2" derivative="743"/>
    </ScalarVariable>
    <!-- 1251 -->
    <ScalarVariable name="der(state.span[5].wdot[43])" valueReference="1251" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[43]">
      <Real unit="m/s2" derivative="744"/>
    </ScalarVariable>
    <!-- 1252 -->
    <ScalarVariable name="der(state.span[5].wdot[44])" valueReference="1252" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[44]">
      <Real unit="m/s2" derivative="745"/>
    </ScalarVariable>
    <!-- 1253 -->
    <ScalarVariable name="der(state.span[5].wdot[45])" valueReference="1253" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[45]">
      <Real unit="m/s2" derivative="746"/>
    </ScalarVariable>
    <!-- 1254 -->
    <ScalarVariable name="der(state.span[5].wdot[46])" valueReference="1254" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[46]">
      <Real unit="m/s2" derivative="747"/>
    </ScalarVariable>
    <!-- 1255 -->
    <ScalarVariable name="der(state.span[5].wdot[47])" valueReference="1255" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[47]">
      <Real unit="m/s2" derivative="748"/>
    </ScalarVariable>
    <!-- 1256 -->
    <ScalarVariable name="der(state.span[5].wdot[48])" valueReference="1256" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[48]">
      <Real unit="m/s2" derivative="749"/>
    </ScalarVariable>
    <!-- 1257 -->
    <ScalarVariable name="der(state.span[5].wdot[49])" valueReference="1257" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[5].wdot[49]">
      <Real unit="m/s2" derivative="750"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="139" dependencies="244 245 247 256"/>
      <Unknown index="140" dependencies="244 245 247"/>
      <Unknown index="141" dependencies="244 245 247 256"/>
      <Unknown index="142" dependencies="126 272 273"/>
      <Unknown index="143" dependencies="285"/>
      <Unknown index="144" dependencies="297 298"/>
      <Unknown index="145" dependencies="126 285"/>
      <Unknown index="146" dependencies="126 244 285"/>
      <Unknown index="147" dependencies="126 132 244 245 247 256 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358"/>
      <Unknown index="148" dependencies="244 245 247 256"/>
      <Unknown index="149"/>
      <Unknown index="150" dependencies="138 247 249 257"/>
      <Unknown index="151" dependencies="138 247 249"/>
      <Unknown index="152" dependencies="138 247 249 257"/>
      <Unknown index="153" dependencies="127 370 371"/>
      <Unknown index="154" dependencies="383"/>
      <Unknown index="155" dependencies="395 396"/>
      <Unknown index="156" dependencies="127 383"/>
      <Unknown index="157" dependencies="127 383"/>
      <Unknown index="158" dependencies="127 133 138 247 249 257 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456"/>
      <Unknown index="159" dependencies="138 247 249 257"/>
      <Unknown index="160"/>
      <Unknown index="161" dependencies="138 249 251 258"/>
      <Unknown index="162" dependencies="138 249 251"/>
      <Unknown index="163" dependencies="138 249 251 258"/>
      <Unknown index="164" dependencies="128 468 469"/>
      <Unknown index="165" dependencies="481"/>
      <Unknown index="166" dependencies="493 494"/>
      <Unknown index="167" dependencies="128 481"/>
      <Unknown index="168" dependencies="128 481"/>
      <Unknown index="169" dependencies="128 134 138 249 251 258 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554"/>
      <Unknown index="170" dependencies="138 249 251 258"/>
      <Unknown index="171"/>
      <Unknown index="172" dependencies="138 251 253 259"/>
      <Unknown index="173" dependencies="138 251 253"/>
      <Unknown index="174" dependencies="138 251 253 259"/>
      <Unknown index="175" dependencies="129 566 567"/>
      <Unknown index="176" dependencies="579"/>
      <Unknown index="177" dependencies="591 592"/>
      <Unknown index="178" dependencies="129 579"/>
      <Unknown index="179" dependencies="129 579"/>
      <Unknown index="180" dependencies="129 135 138 251 253 259 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652"/>
      <Unknown index="181" dependencies="138 251 253 259"/>
      <Unknown index="182"/>
      <Unknown index="183" dependencies="253 254 255 260"/>
      <Unknown index="184" dependencies="253 254 255"/>
      <Unknown index="185" dependencies="253 254 255 260"/>
      <Unknown index="186" dependencies="130 664 665"/>
      <Unknown index="187" dependencies="677"/>
      <Unknown index="188" dependencies="689 690"/>
      <Unknown index="189" dependencies="130 677"/>
      <Unknown index="190" dependencies="130 254 677"/>
      <Unknown index="191" dependencies="130 136 253 254 255 260 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750"/>
      <Unknown index="192" dependencies="253 254 255 260"/>
      <Unknown index="193"/>
      <Unknown index="194" dependencies="245"/>
      <Unknown index="195" dependencies="244"/>
      <Unknown index="196" dependencies="244"/>
      <Unknown index="197" dependencies="244"/>
      <Unknown index="198" dependencies="244 245"/>
      <Unknown index="199" dependencies="122 131 137 244 245 247 256"/>
      <Unknown index="200" dependencies="247"/>
      <Unknown index="201" dependencies="246"/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies="247"/>
      <Unknown index="205" dependencies="249"/>
      <Unknown index="206" dependencies="248"/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies="249"/>
      <Unknown index="210" dependencies="123 131 137 138 247 249 251 257 258"/>
      <Unknown index="211" dependencies="251"/>
      <Unknown index="212" dependencies="250"/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies="251"/>
      <Unknown index="216" dependencies="124 131 137 138 249 251 253 258 259"/>
      <Unknown index="217" dependencies="253"/>
      <Unknown index="218" dependencies="252"/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="220" dependencies=""/>
      <Unknown index="221" dependencies="253"/>
      <Unknown index="222" dependencies="255"/>
      <Unknown index="223" dependencies="254"/>
      <Unknown index="224" dependencies="254"/>
      <Unknown index="225" dependencies="254"/>
      <Unknown index="226" dependencies="254 255"/>
      <Unknown index="227" dependencies="125 131 137 253 254 255 260"/>
      <Unknown index="228" dependencies="138 244 245 247 249 256 257"/>
      <Unknown index="229" dependencies="138 244 245 247 249 256 257"/>
      <Unknown index="230" dependencies="138 244 245 247 249 256 257"/>
      <Unknown index="231" dependencies="138 244 245 247 249 256 257"/>
      <Unknown index="232" dependencies="138 251 253 254 255 259 260"/>
      <Unknown index="233" dependencies="138 251 253 254 255 259 260"/>
      <Unknown index="234" dependencies="138 251 253 254 255 259 260"/>
      <Unknown index="235" dependencies="138 251 253 254 255 259 260"/>
      <Unknown index="236" dependencies="138 249"/>
      <Unknown index="237"/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies="247 249 251 257 258"/>
      <Unknown index="240" dependencies="138 251"/>
      <Unknown index="241"/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies="249 251 253 258 259"/>
    </Outputs>
    <Derivatives>
      <Unknown index="751" dependencies="245"/>
      <Unknown index="752" dependencies="122 131 137 244 245 247 256"/>
      <Unknown index="753" dependencies="247"/>
      <Unknown index="754" dependencies="244 245 247 249 256 257"/>
      <Unknown index="755" dependencies="249"/>
      <Unknown index="756" dependencies="123 131 137 247 249 251 257 258"/>
      <Unknown index="757" dependencies="251"/>
      <Unknown index="758" dependencies="124 131 137 249 251 253 258 259"/>
      <Unknown index="759" dependencies="253"/>
      <Unknown index="760" dependencies="251 253 254 255 259 260"/>
      <Unknown index="761" dependencies="255"/>
      <Unknown index="762" dependencies="125 131 137 253 254 255 260"/>
      <Unknown index="763" dependencies="244 245 247 256"/>
      <Unknown index="764" dependencies="244 245 247 249 256 257"/>
      <Unknown index="765" dependencies="247 249 251 257 258"/>
      <Unknown index="766" dependencies="249 251 253 258 259"/>
      <Unknown index="767" dependencies="251 253 254 255 259 260"/>
      <Unknown index="768" dependencies="310"/>
      <Unknown index="769" dependencies="311"/>
      <Unknown index="770" dependencies="312"/>
      <Unknown index="771" dependencies="313"/>
      <Unknown index="772" dependencies="314"/>
      <Unknown index="773" dependencies="315"/>
      <Unknown index="774" dependencies="316"/>
      <Unknown index="775" dependencies="317"/>
      <Unknown index="776" dependencies="318"/>
      <Unknown index="777" dependencies="319"/>
      <Unknown index="778" dependencies="320"/>
      <Unknown index="779" dependencies="321"/>
      <Unknown index="780" dependencies="322"/>
      <Unknown index="781" dependencies="323"/>
      <Unknown index="782" dependencies="324"/>
      <Unknown index="783" dependencies="325"/>
      <Unknown index="784" dependencies="326"/>
      <Unknown index="785" dependencies="327"/>
      <Unknown index="786" dependencies="328"/>
      <Unknown index="787" dependencies="329"/>
      <Unknown index="788" dependencies="330"/>
      <Unknown index="789" dependencies="331"/>
      <Unknown index="790" dependencies="332"/>
      <Unknown index="791" dependencies="333"/>
      <Unknown index="792" dependencies="334"/>
      <Unknown index="793" dependencies="335"/>
      <Unknown index="794" dependencies="336"/>
      <Unknown index="795" dependencies="337"/>
      <Unknown index="796" dependencies="338"/>
      <Unknown index="797" dependencies="339"/>
      <Unknown index="798" dependencies="340"/>
      <Unknown index="799" dependencies="341"/>
      <Unknown index="800" dependencies="342"/>
      <Unknown index="801" dependencies="343"/>
      <Unknown index="802" dependencies="344"/>
      <Unknown index="803" dependencies="345"/>
      <Unknown index="804" dependencies="346"/>
      <Unknown index="805" dependencies="347"/>
      <Unknown index="806" dependencies="348"/>
      <Unknown index="807" dependencies="349"/>
      <Unknown index="808" dependencies="350"/>
      <Unknown index="809" dependencies="351"/>
      <Unknown index="810" dependencies="352"/>
      <Unknown index="811" dependencies="353"/>
      <Unknown index="812" dependencies="354"/>
      <Unknown index="813" dependencies="355"/>
      <Unknown index="814" dependencies="356"/>
      <Unknown index="815" dependencies="357"/>
      <Unknown index="816" dependencies="358"/>
      <Unknown index="817" dependencies="122 126 131 132 137 244 245 247 249 256 257 261 262 311"/>
      <Unknown index="818" dependencies="122 131 137 244 245 247 249 256 257 261 262 263 310 312"/>
      <Unknown index="819" dependencies="122 131 137 244 245 247 249 256 257 262 263 264 311 313"/>
      <Unknown index="820" dependencies="122 131 137 244 245 247 249 256 257 263 264 265 312 314"/>
      <Unknown index="821" dependencies="122 131 137 244 245 247 249 256 257 264 265 266 313 315"/>
      <Unknown index="822" dependencies="122 131 137 244 245 247 249 256 257 265 266 267 314 316"/>
      <Unknown index="823" dependencies="122 131 137 244 245 247 249 256 257 266 267 268 315 317"/>
      <Unknown index="824" dependencies="122 131 137 244 245 247 249 256 257 267 268 269 316 318"/>
      <Unknown index="825" dependencies="122 131 137 244 245 247 249 256 257 268 269 270 317 319"/>
      <Unknown index="826" dependencies="122 131 137 244 245 247 249 256 257 269 270 271 318 320"/>
      <Unknown index="827" dependencies="122 131 137 244 245 247 249 256 257 270 271 272 319 321"/>
      <Unknown index="828" dependencies="122 131 137 244 245 247 249 256 257 271 272 273 320 322"/>
      <Unknown index="829" dependencies="122 131 137 244 245 247 249 256 257 272 273 274 321 323"/>
      <Unknown index="830" dependencies="122 131 137 244 245 247 249 256 257 273 274 275 322 324"/>
      <Unknown index="831" dependencies="122 131 137 244 245 247 249 256 257 274 275 276 323 325"/>
      <Unknown index="832" dependencies="122 131 137 244 245 247 249 256 257 275 276 277 324 326"/>
      <Unknown index="833" dependencies="122 131 137 244 245 247 249 256 257 276 277 278 325 327"/>
      <Unknown index="834" dependencies="122 131 137 244 245 247 249 256 257 277 278 279 326 328"/>
      <Unknown index="835" dependencies="122 131 137 244 245 247 249 256 257 278 279 280 327 329"/>
      <Unknown index="836" dependencies="122 131 137 244 245 247 249 256 257 279 280 281 328 330"/>
      <Unknown index="837" dependencies="122 131 137 244 245 247 249 256 257 280 281 282 329 331"/>
      <Unknown index="838" dependencies="122 131 137 244 245 247 249 256 257 281 282 283 330 332"/>
      <Unknown index="839" dependencies="122 131 137 244 245 247 249 256 257 282 283 284 331 333"/>
      <Unknown index="840" dependencies="122 131 137 244 245 247 249 256 257 283 284 285 332 334"/>
      <Unknown index="841" dependencies="122 131 137 244 245 247 249 256 257 284 285 286 333 335"/>
      <Unknown index="842" dependencies="122 131 137 244 245 247 249 256 257 285 286 287 334 336"/>
      <Unknown index="843" dependencies="122 131 137 244 245 247 249 256 257 286 287 288 335 337"/>
      <Unknown index="844" dependencies="122 131 137 244 245 247 249 256 257 287 288 289 336 338"/>
      <Unknown index="845" dependencies="122 131 137 244 245 247 249 256 257 288 289 290 337 339"/>
      <Unknown index="846" dependencies="122 131 137 244 245 247 249 256 257 289 290 291 338 340"/>
      <Unknown index="847" dependencies="122 131 137 244 245 247 249 256 257 290 291 292 339 341"/>
      <Unknown index="848" dependencies="122 131 137 244 245 247 249 256 257 291 292 293 340 342"/>
      <Unknown index="849" dependencies="122 131 137 244 245 247 249 256 257 292 293 294 341 343"/>
      <Unknown index="850" dependencies="122 131 137 244 245 247 249 256 257 293 294 295 342 344"/>
      <Unknown index="851" dependencies="122 131 137 244 245 247 249 256 257 294 295 296 343 345"/>
      <Unknown index="852" dependencies="122 131 137 244 245 247 249 256 257 295 296 297 344 346"/>
      <Unknown index="853" dependencies="122 131 137 244 245 247 249 256 257 296 297 298 345 347"/>
      <Unknown index="854" dependencies="122 131 137 244 245 247 249 256 257 297 298 299 346 348"/>
      <Unknown index="855" dependencies="122 131 137 244 245 247 249 256 257 298 299 300 347 349"/>
      <Unknown index="856" dependencies="122 131 137 244 245 247 249 256 257 299 300 301 348 350"/>
      <Unknown index="857" dependencies="122 131 137 244 245 247 249 256 257 300 301 302 349 351"/>
      <Unknown index="858" dependencies="122 131 137 244 245 247 249 256 257 301 302 303 350 352"/>
      <Unknown index="859" dependencies="122 131 137 244 245 247 249 256 257 302 303 304 351 353"/>
      <Unknown index="860" dependencies="122 131 137 244 245 247 249 256 257 303 304 305 352 354"/>
      <Unknown index="861" dependencies="122 131 137 244 245 247 249 256 257 304 305 306 353 355"/>
      <Unknown index="862" dependencies="122 131 137 244 245 247 249 256 257 305 306 307 354 356"/>
      <Unknown index="863" dependencies="122 131 137 244 245 247 249 256 257 306 307 308 355 357"/>
      <Unknown index="864" dependencies="122 131 137 244 245 247 249 256 257 307 308 309 356 358"/>
      <Unknown index="865" dependencies="122 131 137 244 245 247 249 256 257 308 309 357"/>
      <Unknown index="866" dependencies="408"/>
      <Unknown index="867" dependencies="409"/>
      <Unknown index="868" dependencies="410"/>
      <Unknown index="869" dependencies="411"/>
      <Unknown index="870" dependencies="412"/>
      <Unknown index="871" dependencies="413"/>
      <Unknown index="872" dependencies="414"/>
      <Unknown index="873" dependencies="415"/>
      <Unknown index="874" dependencies="416"/>
      <Unknown index="875" dependencies="417"/>
      <Unknown index="876" dependencies="418"/>
      <Unknown index="877" dependencies="419"/>
      <Unknown index="878" dependencies="420"/>
      <Unknown index="879" dependencies="421"/>
      <Unknown index="880" dependencies="422"/>
      <Unknown index="881" dependencies="423"/>
      <Unknown index="882" dependencies="424"/>
      <Unknown index="883" dependencies="425"/>
      <Unknown index="884" dependencies="426"/>
      <Unknown index="885" dependencies="427"/>
      <Unknown index="886" dependencies="428"/>
      <Unknown index="887" dependencies="429"/>
      <Unknown index="888" dependencies="430"/>
      <Unknown index="889" dependencies="431"/>
      <Unknown index="890" dependencies="432"/>
      <Unknown index="891" dependencies="433"/>
      <Unknown index="892" dependencies="434"/>
      <Unknown index="893" dependencies="435"/>
      <Unknown index="894" dependencies="436"/>
      <Unknown index="895" dependencies="437"/>
      <Unknown index="896" dependencies="438"/>
      <Unknown index="897" dependencies="439"/>
      <Unknown index="898" dependencies="440"/>
      <Unknown index="899" dependencies="441"/>
      <Unknown index="900" dependencies="442"/>
      <Unknown index="901" dependencies="443"/>
      <Unknown index="902" dependencies="444"/>
      <Unknown index="903" dependencies="445"/>
      <Unknown index="904" dependencies="446"/>
      <Unknown index="905" dependencies="447"/>
      <Unknown index="906" dependencies="448"/>
      <Unknown index="907" dependencies="449"/>
      <Unknown index="908" dependencies="450"/>
      <Unknown index="909" dependencies="451"/>
      <Unknown index="910" dependencies="452"/>
      <Unknown index="911" dependencies="453"/>
      <Unknown index="912" dependencies="454"/>
      <Unknown index="913" dependencies="455"/>
      <Unknown index="914" dependencies="456"/>
      <Unknown index="915" dependencies="123 127 131 133 137 244 245 247 249 251 256 257 258 359 360 409"/>
      <Unknown index="916" dependencies="123 131 137 244 245 247 249 251 256 257 258 359 360 361 408 410"/>
      <Unknown index="917" dependencies="123 131 137 244 245 247 249 251 256 257 258 360 361 362 409 411"/>
      <Unknown index="918" dependencies="123 131 137 244 245 247 249 251 256 257 258 361 362 363 410 412"/>
      <Unknown index="919" dependencies="123 131 137 244 245 247 249 251 256 257 258 362 363 364 411 413"/>
      <Unknown index="920" dependencies="123 131 137 244 245 247 249 251 256 257 258 363 364 365 412 414"/>
      <Unknown index="921" dependencies="123 131 137 244 245 247 249 251 256 257 258 364 365 366 413 415"/>
      <Unknown index="922" dependencies="123 131 137 244 245 247 249 251 256 257 258 365 366 367 414 416"/>
      <Unknown index="923" dependencies="123 131 137 244 245 247 249 251 256 257 258 366 367 368 415 417"/>
      <Unknown index="924" dependencies="123 131 137 244 245 247 249 251 256 257 258 367 368 369 416 418"/>
      <Unknown index="925" dependencies="123 131 137 244 245 247 249 251 256 257 258 368 369 370 417 419"/>
      <Unknown index="926" dependencies="123 131 137 244 245 247 249 251 256 257 258 369 370 371 418 420"/>
      <Unknown index="927" dependencies="123 131 137 244 245 247 249 251 256 257 258 370 371 372 419 421"/>
      <Unknown index="928" dependencies="123 131 137 244 245 247 249 251 256 257 258 371 372 373 420 422"/>
      <Unknown index="929" dependencies="123 131 137 244 245 247 249 251 256 257 258 372 373 374 421 423"/>
      <Unknown index="930" dependencies="123 131 137 244 245 247 249 251 256 257 258 373 374 375 422 424"/>
      <Unknown index="931" dependencies="123 131 137 244 245 247 249 251 256 257 258 374 375 376 423 425"/>
      <Unknown index="932" dependencies="123 131 137 244 245 247 249 251 256 257 258 375 376 377 424 426"/>
      <Unknown index="933" dependencies="123 131 137 244 245 247 249 251 256 257 258 376 377 378 425 427"/>
      <Unknown index="934" dependencies="123 131 137 244 245 247 249 251 256 257 258 377 378 379 426 428"/>
      <Unknown index="935" dependencies="123 131 137 244 245 247 249 251 256 257 258 378 379 380 427 429"/>
      <Unknown index="936" dependencies="123 131 137 244 245 247 249 251 256 257 258 379 380 381 428 430"/>
      <Unknown index="937" dependencies="123 131 137 244 245 247 249 251 256 257 258 380 381 382 429 431"/>
      <Unknown index="938" dependencies="123 131 137 244 245 247 249 251 256 257 258 381 382 383 430 432"/>
      <Unknown index="939" dependencies="123 131 137 244 245 247 249 251 256 257 258 382 383 384 431 433"/>
      <Unknown index="940" dependencies="123 131 137 244 245 247 249 251 256 257 258 383 384 385 432 434"/>
      <Unknown index="941" dependencies="123 131 137 244 245 247 249 251 256 257 258 384 385 386 433 435"/>
      <Unknown index="942" dependencies="123 131 137 244 245 247 249 251 256 257 258 385 386 387 434 436"/>
      <Unknown index="943" dependencies="123 131 137 244 245 247 249 251 256 257 258 386 387 388 435 437"/>
      <Unknown index="944" dependencies="123 131 137 244 245 247 249 251 256 257 258 387 388 389 436 438"/>
      <Unknown index="945" dependencies="123 131 137 244 245 247 249 251 256 257 258 388 389 390 437 439"/>
      <Unknown index="946" dependencies="123 131 137 244 245 247 249 251 256 257 258 389 390 391 438 440"/>
      <Unknown index="947" dependencies="123 131 137 244 245 247 249 251 256 257 258 390 391 392 439 441"/>
      <Unknown index="948" dependencies="123 131 137 244 245 247 249 251 256 257 258 391 392 393 440 442"/>
      <Unknown index="949" dependencies="123 131 137 244 245 247 249 251 256 257 258 392 393 394 441 443"/>
      <Unknown index="950" dependencies="123 131 137 244 245 247 249 251 256 257 258 393 394 395 442 444"/>
      <Unknown index="951" dependencies="123 131 137 244 245 247 249 251 256 257 258 394 395 396 443 445"/>
      <Unknown index="952" dependencies="123 131 137 244 245 247 249 251 256 257 258 395 396 397 444 446"/>
      <Unknown index="953" dependencies="123 131 137 244 245 247 249 251 256 257 258 396 397 398 445 447"/>
      <Unknown index="954" dependencies="123 131 137 244 245 247 249 251 256 257 258 397 398 399 446 448"/>
      <Unknown index="955" dependencies="123 131 137 244 245 247 249 251 256 257 258 398 399 400 447 449"/>
      <Unknown index="956" dependencies="123 131 137 244 245 247 249 251 256 257 258 399 400 401 448 450"/>
      <Unknown index="957" dependencies="123 131 137 244 245 247 249 251 256 257 258 400 401 402 449 451"/>
      <Unknown index="958" dependencies="123 131 137 244 245 247 249 251 256 257 258 401 402 403 450 452"/>
      <Unknown index="959" dependencies="123 131 137 244 245 247 249 251 256 257 258 402 403 404 451 453"/>
      <Unknown index="960" dependencies="123 131 137 244 245 247 249 251 256 257 258 403 404 405 452 454"/>
      <Unknown index="961" dependencies="123 131 137 244 245 247 249 251 256 257 258 404 405 406 453 455"/>
      <Unknown index="962" dependencies="123 131 137 244 245 247 249 251 256 257 258 405 406 407 454 456"/>
      <Unknown index="963" dependencies="123 131 137 244 245 247 249 251 256 257 258 406 407 455"/>
      <Unknown index="964" dependencies="506"/>
      <Unknown index="965" dependencies="507"/>
      <Unknown index="966" dependencies="508"/>
      <Unknown index="967" dependencies="509"/>
      <Unknown index="968" dependencies="510"/>
      <Unknown index="969" dependencies="511"/>
      <Unknown index="970" dependencies="512"/>
      <Unknown index="971" dependencies="513"/>
      <Unknown index="972" dependencies="514"/>
      <Unknown index="973" dependencies="515"/>
      <Unknown index="974" dependencies="516"/>
      <Unknown index="975" dependencies="517"/>
      <Unknown index="976" dependencies="518"/>
      <Unknown index="977" dependencies="519"/>
      <Unknown index="978" dependencies="520"/>
      <Unknown index="979" dependencies="521"/>
      <Unknown index="980" dependencies="522"/>
      <Unknown index="981" dependencies="523"/>
      <Unknown index="982" dependencies="524"/>
      <Unknown index="983" dependencies="525"/>
      <Unknown index="984" dependencies="526"/>
      <Unknown index="985" dependencies="527"/>
      <Unknown index="986" dependencies="528"/>
      <Unknown index="987" dependencies="529"/>
      <Unknown index="988" dependencies="530"/>
      <Unknown index="989" dependencies="531"/>
      <Unknown index="990" dependencies="532"/>
      <Unknown index="991" dependencies="533"/>
      <Unknown index="992" dependencies="534"/>
      <Unknown index="993" dependencies="535"/>
      <Unknown index="994" dependencies="536"/>
      <Unknown index="995" dependencies="537"/>
      <Unknown index="996" dependencies="538"/>
      <Unknown index="997" dependencies="539"/>
      <Unknown index="998" dependencies="540"/>
      <Unknown index="999" dependencies="541"/>
      <Unknown index="1000" dependencies="542"/>
      <Unknown index="1001" dependencies="543"/>
      <Unknown index="1002" dependencies="544"/>
      <Unknown index="1003" dependencies="545"/>
      <Unknown index="1004" dependencies="546"/>
      <Unknown index="1005" dependencies="547"/>
      <Unknown index="1006" dependencies="548"/>
      <Unknown index="1007" dependencies="549"/>
      <Unknown index="1008" dependencies="550"/>
      <Unknown index="1009" dependencies="551"/>
      <Unknown index="1010" dependencies="552"/>
      <Unknown index="1011" dependencies="553"/>
      <Unknown index="1012" dependencies="554"/>
      <Unknown index="1013" dependencies="123 124 128 131 134 137 247 249 251 253 257 258 259 457 458 507"/>
      <Unknown index="1014" dependencies="123 124 131 137 247 249 251 253 257 258 259 457 458 459 506 508"/>
      <Unknown index="1015" dependencies="123 124 131 137 247 249 251 253 257 258 259 458 459 460 507 509"/>
      <Unknown index="1016" dependencies="123 124 131 137 247 249 251 253 257 258 259 459 460 461 508 510"/>
      <Unknown index="1017" dependencies="123 124 131 137 247 249 251 253 257 259 460 461 462 509 511"/>
      <Unknown index="1018" dependencies="123 124 131 137 247 249 251 253 257 258 259 461 462 463 510 512"/>
      <Unknown index="1019" dependencies="123 124 131 137 247 249 251 253 257 258 259 462 463 464 511 513"/>
      <Unknown index="1020" dependencies="123 124 131 137 247 249 251 253 257 258 259 463 464 465 512 514"/>
      <Unknown index="1021" dependencies="123 124 131 137 247 249 251 253 257 258 259 464 465 466 513 515"/>
      <Unknown index="1022" dependencies="123 124 131 137 247 249 251 253 257 258 259 465 466 467 514 516"/>
      <Unknown index="1023" dependencies="123 124 131 137 247 249 251 253 257 258 259 466 467 468 515 517"/>
      <Unknown index="1024" dependencies="123 124 131 137 247 249 251 253 257 258 259 467 468 469 516 518"/>
      <Unknown index="1025" dependencies="123 124 131 137 247 249 251 253 257 258 259 468 469 470 517 519"/>
      <Unknown index="1026" dependencies="123 124 131 137 247 249 251 253 257 258 259 469 470 471 518 520"/>
      <Unknown index="1027" dependencies="123 124 131 137 247 249 251 253 257 258 259 470 471 472 519 521"/>
      <Unknown index="1028" dependencies="123 124 131 137 247 249 251 253 257 258 259 471 472 473 520 522"/>
      <Unknown index="1029" dependencies="123 124 131 137 247 249 251 253 257 258 259 472 473 474 521 523"/>
      <Unknown index="1030" dependencies="123 124 131 137 247 249 251 253 257 259 473 474 475 522 524"/>
      <Unknown index="1031" dependencies="123 124 131 137 247 249 251 253 257 258 259 474 475 476 523 525"/>
      <Unknown index="1032" dependencies="123 124 131 137 247 249 251 253 257 258 259 475 476 477 524 526"/>
      <Unknown index="1033" dependencies="123 124 131 137 247 249 251 253 257 258 259 476 477 478 525 527"/>
      <Unknown index="1034" dependencies="123 124 131 137 247 249 251 253 257 258 259 477 478 479 526 528"/>
      <Unknown index="1035" dependencies="123 124 131 137 247 249 251 253 257 258 259 478 479 480 527 529"/>
      <Unknown index="1036" dependencies="123 124 131 137 247 249 251 253 257 258 259 479 480 481 528 530"/>
      <Unknown index="1037" dependencies="123 124 131 137 247 249 251 253 257 258 259 480 481 482 529 531"/>
      <Unknown index="1038" dependencies="123 124 131 137 247 249 251 253 257 258 259 481 482 483 530 532"/>
      <Unknown index="1039" dependencies="123 124 131 137 247 249 251 253 257 258 259 482 483 484 531 533"/>
      <Unknown index="1040" dependencies="123 124 131 137 247 249 251 253 257 258 259 483 484 485 532 534"/>
      <Unknown index="1041" dependencies="123 124 131 137 247 249 251 253 257 258 259 484 485 486 533 535"/>
      <Unknown index="1042" dependencies="123 124 131 137 247 249 251 253 257 258 259 485 486 487 534 536"/>
      <Unknown index="1043" dependencies="123 124 131 137 247 249 251 253 257 259 486 487 488 535 537"/>
      <Unknown index="1044" dependencies="123 124 131 137 247 249 251 253 257 258 259 487 488 489 536 538"/>
      <Unknown index="1045" dependencies="123 124 131 137 247 249 251 253 257 258 259 488 489 490 537 539"/>
      <Unknown index="1046" dependencies="123 124 131 137 247 249 251 253 257 258 259 489 490 491 538 540"/>
      <Unknown index="1047" dependencies="123 124 131 137 247 249 251 253 257 258 259 490 491 492 539 541"/>
      <Unknown index="1048" dependencies="123 124 131 137 247 249 251 253 257 258 259 491 492 493 540 542"/>
      <Unknown index="1049" dependencies="123 124 131 137 247 249 251 253 257 258 259 492 493 494 541 543"/>
      <Unknown index="1050" dependencies="123 124 131 137 247 249 251 253 257 258 259 493 494 495 542 544"/>
      <Unknown index="1051" dependencies="123 124 131 137 247 249 251 253 257 258 259 494 495 496 543 545"/>
      <Unknown index="1052" dependencies="123 124 131 137 247 249 251 253 257 258 259 495 496 497 544 546"/>
      <Unknown index="1053" dependencies="123 124 131 137 247 249 251 253 257 258 259 496 497 498 545 547"/>
      <Unknown index="1054" dependencies="123 124 131 137 247 249 251 253 257 258 259 497 498 499 546 548"/>
      <Unknown index="1055" dependencies="123 124 131 137 247 249 251 253 257 258 259 498 499 500 547 549"/>
      <Unknown index="1056" dependencies="123 124 131 137 247 249 251 253 257 259 499 500 501 548 550"/>
      <Unknown index="1057" dependencies="123 124 131 137 247 249 251 253 257 258 259 500 501 502 549 551"/>
      <Unknown index="1058" dependencies="123 124 131 137 247 249 251 253 257 258 259 501 502 503 550 552"/>
      <Unknown index="1059" dependencies="123 124 131 137 247 249 251 253 257 258 259 502 503 504 551 553"/>
      <Unknown index="1060" dependencies="123 124 131 137 247 249 251 253 257 258 259 503 504 505 552 554"/>
      <Unknown index="1061" dependencies="123 124 131 137 247 249 251 253 257 258 259 504 505 553"/>
      <Unknown index="1062" dependencies="604"/>
      <Unknown index="1063" dependencies="605"/>
      <Unknown index="1064" dependencies="606"/>
      <Unknown index="1065" dependencies="607"/>
      <Unknown index="1066" dependencies="608"/>
      <Unknown index="1067" dependencies="609"/>
      <Unknown index="1068" dependencies="610"/>
      <Unknown index="1069" dependencies="611"/>
      <Unknown index="1070" dependencies="612"/>
      <Unknown index="1071" dependencies="613"/>
      <Unknown index="1072" dependencies="614"/>
      <Unknown index="1073" dependencies="615"/>
      <Unknown index="1074" dependencies="616"/>
      <Unknown index="1075" dependencies="617"/>
      <Unknown index="1076" dependencies="618"/>
      <Unknown index="1077" dependencies="619"/>
      <Unknown index="1078" dependencies="620"/>
      <Unknown index="1079" dependencies="621"/>
      <Unknown index="1080" dependencies="622"/>
      <Unknown index="1081" dependencies="623"/>
      <Unknown index="1082" dependencies="624"/>
      <Unknown index="1083" dependencies="625"/>
      <Unknown index="1084" dependencies="626"/>
      <Unknown index="1085" dependencies="627"/>
      <Unknown index="1086" dependencies="628"/>
      <Unknown index="1087" dependencies="629"/>
      <Unknown index="1088" dependencies="630"/>
      <Unknown index="1089" dependencies="631"/>
      <Unknown index="1090" dependencies="632"/>
      <Unknown index="1091" dependencies="633"/>
      <Unknown index="1092" dependencies="634"/>
      <Unknown index="1093" dependencies="635"/>
      <Unknown index="1094" dependencies="636"/>
      <Unknown index="1095" dependencies="637"/>
      <Unknown index="1096" dependencies="638"/>
      <Unknown index="1097" dependencies="639"/>
      <Unknown index="1098" dependencies="640"/>
      <Unknown index="1099" dependencies="641"/>
      <Unknown index="1100" dependencies="642"/>
      <Unknown index="1101" dependencies="643"/>
      <Unknown index="1102" dependencies="644"/>
      <Unknown index="1103" dependencies="645"/>
      <Unknown index="1104" dependencies="646"/>
      <Unknown index="1105" dependencies="647"/>
      <Unknown index="1106" dependencies="648"/>
      <Unknown index="1107" dependencies="649"/>
      <Unknown index="1108" dependencies="650"/>
      <Unknown index="1109" dependencies="651"/>
      <Unknown index="1110" dependencies="652"/>
      <Unknown index="1111" dependencies="124 129 131 135 137 249 251 253 254 255 258 259 260 555 556 605"/>
      <Unknown index="1112" dependencies="124 131 137 249 251 253 254 255 258 259 260 555 556 557 604 606"/>
      <Unknown index="1113" dependencies="124 131 137 249 251 253 254 255 258 259 260 556 557 558 605 607"/>
      <Unknown index="1114" dependencies="124 131 137 249 251 253 254 255 258 259 260 557 558 559 606 608"/>
      <Unknown index="1115" dependencies="124 131 137 249 251 253 254 255 258 259 260 558 559 560 607 609"/>
      <Unknown index="1116" dependencies="124 131 137 249 251 253 254 255 258 259 260 559 560 561 608 610"/>
      <Unknown index="1117" dependencies="124 131 137 249 251 253 254 255 258 259 260 560 561 562 609 611"/>
      <Unknown index="1118" dependencies="124 131 137 249 251 253 254 255 258 259 260 561 562 563 610 612"/>
      <Unknown index="1119" dependencies="124 131 137 249 251 253 254 255 258 259 260 562 563 564 611 613"/>
      <Unknown index="1120" dependencies="124 131 137 249 251 253 254 255 258 259 260 563 564 565 612 614"/>
      <Unknown index="1121" dependencies="124 131 137 249 251 253 254 255 258 259 260 564 565 566 613 615"/>
      <Unknown index="1122" dependencies="124 131 137 249 251 253 254 255 258 259 260 565 566 567 614 616"/>
      <Unknown index="1123" dependencies="124 131 137 249 251 253 254 255 258 259 260 566 567 568 615 617"/>
      <Unknown index="1124" dependencies="124 131 137 249 251 253 254 255 258 259 260 567 568 569 616 618"/>
      <Unknown index="1125" dependencies="124 131 137 249 251 253 254 255 258 259 260 568 569 570 617 619"/>
      <Unknown index="1126" dependencies="124 131 137 249 251 253 254 255 258 259 260 569 570 571 618 620"/>
      <Unknown index="1127" dependencies="124 131 137 249 251 253 254 255 258 259 260 570 571 572 619 621"/>
      <Unknown index="1128" dependencies="124 131 137 249 251 253 254 255 258 259 260 571 572 573 620 622"/>
      <Unknown index="1129" dependencies="124 131 137 249 251 253 254 255 258 259 260 572 573 574 621 623"/>
      <Unknown index="1130" dependencies="124 131 137 249 251 253 254 255 258 259 260 573 574 575 622 624"/>
      <Unknown index="1131" dependencies="124 131 137 249 251 253 254 255 258 259 260 574 575 576 623 625"/>
      <Unknown index="1132" dependencies="124 131 137 249 251 253 254 255 258 259 260 575 576 577 624 626"/>
      <Unknown index="1133" dependencies="124 131 137 249 251 253 254 255 258 259 260 576 577 578 625 627"/>
      <Unknown index="1134" dependencies="124 131 137 249 251 253 254 255 258 259 260 577 578 579 626 628"/>
      <Unknown index="1135" dependencies="124 131 137 249 251 253 254 255 258 259 260 578 579 580 627 629"/>
      <Unknown index="1136" dependencies="124 131 137 249 251 253 254 255 258 259 260 579 580 581 628 630"/>
      <Unknown index="1137" dependencies="124 131 137 249 251 253 254 255 258 259 260 580 581 582 629 631"/>
      <Unknown index="1138" dependencies="124 131 137 249 251 253 254 255 258 259 260 581 582 583 630 632"/>
      <Unknown index="1139" dependencies="124 131 137 249 251 253 254 255 258 259 260 582 583 584 631 633"/>
      <Unknown index="1140" dependencies="124 131 137 249 251 253 254 255 258 259 260 583 584 585 632 634"/>
      <Unknown index="1141" dependencies="124 131 137 249 251 253 254 255 258 259 260 584 585 586 633 635"/>
      <Unknown index="1142" dependencies="124 131 137 249 251 253 254 255 258 259 260 585 586 587 634 636"/>
      <Unknown index="1143" dependencies="124 131 137 249 251 253 254 255 258 259 260 586 587 588 635 637"/>
      <Unknown index="1144" dependencies="124 131 137 249 251 253 254 255 258 259 260 587 588 589 636 638"/>
      <Unknown index="1145" dependencies="124 131 137 249 251 253 254 255 258 259 260 588 589 590 637 639"/>
      <Unknown index="1146" dependencies="124 131 137 249 251 253 254 255 258 259 260 589 590 591 638 640"/>
      <Unknown index="1147" dependencies="124 131 137 249 251 253 254 255 258 259 260 590 591 592 639 641"/>
      <Unknown index="1148" dependencies="124 131 137 249 251 253 254 255 258 259 260 591 592 593 640 642"/>
      <Unknown index="1149" dependencies="124 131 137 249 251 253 254 255 258 259 260 592 593 594 641 643"/>
      <Unknown index="1150" dependencies="124 131 137 249 251 253 254 255 258 259 260 593 594 595 642 644"/>
      <Unknown index="1151" dependencies="124 131 137 249 251 253 254 255 258 259 260 594 595 596 643 645"/>
      <Unknown index="1152" dependencies="124 131 137 249 251 253 254 255 258 259 260 595 596 597 644 646"/>
      <Unknown index="1153" dependencies="124 131 137 249 251 253 254 255 258 259 260 596 597 598 645 647"/>
      <Unknown index="1154" dependencies="124 131 137 249 251 253 254 255 258 259 260 597 598 599 646 648"/>
      <Unknown index="1155" dependencies="124 131 137 249 251 253 254 255 258 259 260 598 599 600 647 649"/>
      <Unknown index="1156" dependencies="124 131 137 249 251 253 254 255 258 259 260 599 600 601 648 650"/>
      <Unknown index="1157" dependencies="124 131 137 249 251 253 254 255 258 259 260 600 601 602 649 651"/>
      <Unknown index="1158" dependencies="124 131 137 249 251 253 254 255 258 259 260 601 602 603 650 652"/>
      <Unknown index="1159" dependencies="124 131 137 249 251 253 254 255 258 259 260 602 603 651"/>
      <Unknown index="1160" dependencies="702"/>
      <Unknown index="1161" dependencies="703"/>
      <Unknown index="1162" dependencies="704"/>
      <Unknown index="1163" dependencies="705"/>
      <Unknown index="1164" dependencies="706"/>
      <Unknown index="1165" dependencies="707"/>
      <Unknown index="1166" dependencies="708"/>
      <Unknown index="1167" dependencies="709"/>
      <Unknown index="1168" dependencies="710"/>
      <Unknown index="1169" dependencies="711"/>
      <Unknown index="1170" dependencies="712"/>
      <Unknown index="1171" dependencies="713"/>
      <Unknown index="1172" dependencies="714"/>
      <Unknown index="1173" dependencies="715"/>
      <Unknown index="1174" dependencies="716"/>
      <Unknown index="1175" dependencies="717"/>
      <Unknown index="1176" dependencies="718"/>
      <Unknown index="1177" dependencies="719"/>
      <Unknown index="1178" dependencies="720"/>
      <Unknown index="1179" dependencies="721"/>
      <Unknown index="1180" dependencies="722"/>
      <Unknown index="1181" dependencies="723"/>
      <Unknown index="1182" dependencies="724"/>
      <Unknown index="1183" dependencies="725"/>
      <Unknown index="1184" dependencies="726"/>
      <Unknown index="1185" dependencies="727"/>
      <Unknown index="1186" dependencies="728"/>
      <Unknown index="1187" dependencies="729"/>
      <Unknown index="1188" dependencies="730"/>
      <Unknown index="1189" dependencies="731"/>
      <Unknown index="1190" dependencies="732"/>
      <Unknown index="1191" dependencies="733"/>
      <Unknown index="1192" dependencies="734"/>
      <Unknown index="1193" dependencies="735"/>
      <Unknown index="1194" dependencies="736"/>
      <Unknown index="1195" dependencies="737"/>
      <Unknown index="1196" dependencies="738"/>
      <Unknown index="1197" dependencies="739"/>
      <Unknown index="1198" dependencies="740"/>
      <Unknown index="1199" dependencies="741"/>
      <Unknown index="1200" dependencies="742"/>
      <Unknown index="1201" dependencies="743"/>
      <Unknown index="1202" dependencies="744"/>
      <Unknown index="1203" dependencies="745"/>
      <Unknown index="1204" dependencies="746"/>
      <Unknown index="1205" dependencies="747"/>
      <Unknown index="1206" dependencies="748"/>
      <Unknown index="1207" dependencies="749"/>
      <Unknown index="1208" dependencies="750"/>
      <Unknown index="1209" dependencies="125 130 131 136 137 251 253 254 255 259 260 653 654 703"/>
      <Unknown index="1210" dependencies="125 131 137 251 253 254 255 259 260 653 654 655 702 704"/>
      <Unknown index="1211" dependencies="125 131 137 251 253 254 255 259 260 654 655 656 703 705"/>
      <Unknown index="1212" dependencies="125 131 137 251 253 254 255 259 260 655 656 657 704 706"/>
      <Unknown index="1213" dependencies="125 131 137 251 253 254 255 259 260 656 657 658 705 707"/>
      <Unknown index="1214" dependencies="125 131 137 251 253 254 255 259 260 657 658 659 706 708"/>
      <Unknown index="1215" dependencies="125 131 137 251 253 254 255 259 260 658 659 660 707 709"/>
      <Unknown index="1216" dependencies="125 131 137 251 253 254 255 259 260 659 660 661 708 710"/>
      <Unknown index="1217" dependencies="125 131 137 251 253 254 255 259 260 660 661 662 709 711"/>
      <Unknown index="1218" dependencies="125 131 137 251 253 254 255 259 260 661 662 663 710 712"/>
      <Unknown index="1219" dependencies="125 131 137 251 253 254 255 259 260 662 663 664 711 713"/>
      <Unknown index="1220" dependencies="125 131 137 251 253 254 255 259 260 663 664 665 712 714"/>
      <Unknown index="1221" dependencies="125 131 137 251 253 254 255 259 260 664 665 666 713 715"/>
      <Unknown index="1222" dependencies="125 131 137 251 253 254 255 259 260 665 666 667 714 716"/>
      <Unknown index="1223" dependencies="125 131 137 251 253 254 255 259 260 666 667 668 715 717"/>
      <Unknown index="1224" dependencies="125 131 137 251 253 254 255 259 260 667 668 669 716 718"/>
      <Unknown index="1225" dependencies="125 131 137 251 253 254 255 259 260 668 669 670 717 719"/>
      <Unknown index="1226" dependencies="125 131 137 251 253 254 255 259 260 669 670 671 718 720"/>
      <Unknown index="1227" dependencies="125 131 137 251 253 254 255 259 260 670 671 672 719 721"/>
      <Unknown index="1228" dependencies="125 131 137 251 253 254 255 259 260 671 672 673 720 722"/>
      <Unknown index="1229" dependencies="125 131 137 251 253 254 255 259 260 672 673 674 721 723"/>
      <Unknown index="1230" dependencies="125 131 137 251 253 254 255 259 260 673 674 675 722 724"/>
      <Unknown index="1231" dependencies="125 131 137 251 253 254 255 259 260 674 675 676 723 725"/>
      <Unknown index="1232" dependencies="125 131 137 251 253 254 255 259 260 675 676 677 724 726"/>
      <Unknown index="1233" dependencies="125 131 137 251 253 254 255 259 260 676 677 678 725 727"/>
      <Unknown index="1234" dependencies="125 131 137 251 253 254 255 259 260 677 678 679 726 728"/>
      <Unknown index="1235" dependencies="125 131 137 251 253 254 255 259 260 678 679 680 727 729"/>
      <Unknown index="1236" dependencies="125 131 137 251 253 254 255 259 260 679 680 681 728 730"/>
      <Unknown index="1237" dependencies="125 131 137 251 253 254 255 259 260 680 681 682 729 731"/>
      <Unknown index="1238" dependencies="125 131 137 251 253 254 255 259 260 681 682 683 730 732"/>
      <Unknown index="1239" dependencies="125 131 137 251 253 254 255 259 260 682 683 684 731 733"/>
      <Unknown index="1240" dependencies="125 131 137 251 253 254 255 259 260 683 684 685 732 734"/>
      <Unknown index="1241" dependencies="125 131 137 251 253 254 255 259 260 684 685 686 733 735"/>
      <Unknown index="1242" dependencies="125 131 137 251 253 254 255 259 260 685 686 687 734 736"/>
      <Unknown index="1243" dependencies="125 131 137 251 253 254 255 259 260 686 687 688 735 737"/>
      <Unknown index="1244" dependencies="125 131 137 251 253 254 255 259 260 687 688 689 736 738"/>
      <Unknown index="1245" dependencies="125 131 137 251 253 254 255 259 260 688 689 690 737 739"/>
      <Unknown index="1246" dependencies="125 131 137 251 253 254 255 259 260 689 690 691 738 740"/>
      <Unknown index="1247" dependencies="125 131 137 251 253 254 255 259 260 690 691 692 739 741"/>
      <Unknown index="1248" dependencies="125 131 137 251 253 254 255 259 260 691 692 693 740 742"/>
      <Unknown index="1249" dependencies="125 131 137 251 253 254 255 259 260 692 693 694 741 743"/>
      <Unknown index="1250" dependencies="125 131 137 251 253 254 255 259 260 693 694 695 742 744"/>
      <Unknown index="1251" dependencies="125 131 137 251 253 254 255 259 260 694 695 696 743 745"/>
      <Unknown index="1252" dependencies="125 131 137 251 253 254 255 259 260 695 696 697 744 746"/>
      <Unknown index="1253" dependencies="125 131 137 251 253 254 255 259 260 696 697 698 745 747"/>
      <Unknown index="1254" dependencies="125 131 137 251 253 254 255 259 260 697 698 699 746 748"/>
      <Unknown index="1255" dependencies="125 131 137 251 253 254 255 259 260 698 699 700 747 749"/>
      <Unknown index="1256" dependencies="125 131 137 251 253 254 255 259 260 699 700 701 748 750"/>
      <Unknown index="1257" dependencies="125 131 137 251 253 254 255 259 260 700 701 749"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
      <Unknown index="517"/>
      <Unknown index="518"/>
      <Unknown index="519"/>
      <Unknown index="520"/>
      <Unknown index="521"/>
      <Unknown index="522"/>
      <Unknown index="523"/>
      <Unknown index="524"/>
      <Unknown index="525"/>
      <Unknown index="526"/>
      <Unknown index="527"/>
      <Unknown index="528"/>
      <Unknown index="529"/>
      <Unknown index="530"/>
      <Unknown index="531"/>
      <Unknown index="532"/>
      <Unknown index="533"/>
      <Unknown index="534"/>
      <Unknown index="535"/>
      <Unknown index="536"/>
      <Unknown index="537"/>
      <Unknown index="538"/>
      <Unknown index="539"/>
      <Unknown index="540"/>
      <Unknown index="541"/>
      <Unknown index="542"/>
      <Unknown index="543"/>
      <Unknown index="544"/>
      <Unknown index="545"/>
      <Unknown index="546"/>
      <Unknown index="547"/>
      <Unknown index="548"/>
      <Unknown index="549"/>
      <Unknown index="550"/>
      <Unknown index="551"/>
      <Unknown index="552"/>
      <Unknown index="553"/>
      <Unknown index="554"/>
      <Unknown index="555"/>
      <Unknown index="556"/>
      <Unknown index="557"/>
      <Unknown index="558"/>
      <Unknown index="559"/>
      <Unknown index="560"/>
      <Unknown index="561"/>
      <Unknown index="562"/>
      <Unknown index="563"/>
      <Unknown index="564"/>
      <Unknown index="565"/>
      <Unknown index="566"/>
      <Unknown index="567"/>
      <Unknown index="568"/>
      <Unknown index="569"/>
      <Unknown index="570"/>
      <Unknown index="571"/>
      <Unknown index="572"/>
      <Unknown index="573"/>
      <Unknown index="574"/>
      <Unknown index="575"/>
      <Unknown index="576"/>
      <Unknown index="577"/>
      <Unknown index="578"/>
      <Unknown index="579"/>
      <Unknown index="580"/>
      <Unknown index="581"/>
      <Unknown index="582"/>
      <Unknown index="583"/>
      <Unknown index="584"/>
      <Unknown index="585"/>
      <Unknown index="586"/>
      <Unknown index="587"/>
      <Unknown index="588"/>
      <Unknown index="589"/>
      <Unknown index="590"/>
      <Unknown index="591"/>
      <Unknown index="592"/>
      <Unknown index="593"/>
      <Unknown index="594"/>
      <Unknown index="595"/>
      <Unknown index="596"/>
      <Unknown index="597"/>
      <Unknown index="598"/>
      <Unknown index="599"/>
      <Unknown index="600"/>
      <Unknown index="601"/>
      <Unknown index="602"/>
      <Unknown index="603"/>
      <Unknown index="604"/>
      <Unknown index="605"/>
      <Unknown index="606"/>
      <Unknown index="607"/>
      <Unknown index="608"/>
      <Unknown index="609"/>
      <Unknown index="610"/>
      <Unknown index="611"/>
      <Unknown index="612"/>
      <Unknown index="613"/>
      <Unknown index="614"/>
      <Unknown index="615"/>
      <Unknown index="616"/>
      <Unknown index="617"/>
      <Unknown index="618"/>
      <Unknown index="619"/>
      <Unknown index="620"/>
      <Unknown index="621"/>
      <Unknown index="622"/>
      <Unknown index="623"/>
      <Unknown index="624"/>
      <Unknown index="625"/>
      <Unknown index="626"/>
      <Unknown index="627"/>
      <Unknown index="628"/>
      <Unknown index="629"/>
      <Unknown index="630"/>
      <Unknown index="631"/>
      <Unknown index="632"/>
      <Unknown index="633"/>
      <Unknown index="634"/>
      <Unknown index="635"/>
      <Unknown index="636"/>
      <Unknown index="637"/>
      <Unknown index="638"/>
      <Unknown index="639"/>
      <Unknown index="640"/>
      <Unknown index="641"/>
      <Unknown index="642"/>
      <Unknown index="643"/>
      <Unknown index="644"/>
      <Unknown index="645"/>
      <Unknown index="646"/>
      <Unknown index="647"/>
      <Unknown index="648"/>
      <Unknown index="649"/>
      <Unknown index="650"/>
      <Unknown index="651"/>
      <Unknown index="652"/>
      <Unknown index="653"/>
      <Unknown index="654"/>
      <Unknown index="655"/>
      <Unknown index="656"/>
      <Unknown index="657"/>
      <Unknown index="658"/>
      <Unknown index="659"/>
      <Unknown index="660"/>
      <Unknown index="661"/>
      <Unknown index="662"/>
      <Unknown index="663"/>
      <Unknown index="664"/>
      <Unknown index="665"/>
      <Unknown index="666"/>
      <Unknown index="667"/>
      <Unknown index="668"/>
      <Unknown index="669"/>
      <Unknown index="670"/>
      <Unknown index="671"/>
      <Unknown index="672"/>
      <Unknown index="673"/>
      <Unknown index="674"/>
      <Unknown index="675"/>
      <Unknown index="676"/>
      <Unknown index="677"/>
      <Unknown index="678"/>
      <Unknown index="679"/>
      <Unknown index="680"/>
      <Unknown index="681"/>
      <Unknown index="682"/>
      <Unknown index="683"/>
      <Unknown index="684"/>
      <Unknown index="685"/>
      <Unknown index="686"/>
      <Unknown index="687"/>
      <Unknown index="688"/>
      <Unknown index="689"/>
      <Unknown index="690"/>
      <Unknown index="691"/>
      <Unknown index="692"/>
      <Unknown index="693"/>
      <Unknown index="694"/>
      <Unknown index="695"/>
      <Unknown index="696"/>
      <Unknown index="697"/>
      <Unknown index="698"/>
      <Unknown index="699"/>
      <Unknown index="700"/>
      <Unknown index="701"/>
      <Unknown index="702"/>
      <Unknown index="703"/>
      <Unknown index="704"/>
      <Unknown index="705"/>
      <Unknown index="706"/>
      <Unknown index="707"/>
      <Unknown index="708"/>
      <Unknown index="709"/>
      <Unknown index="710"/>
      <Unknown index="711"/>
      <Unknown index="712"/>
      <Unknown index="713"/>
      <Unknown index="714"/>
      <Unknown index="715"/>
      <Unknown index="716"/>
      <Unknown index="717"/>
      <Unknown index="718"/>
      <Unknown index="719"/>
      <Unknown index="720"/>
      <Unknown index="721"/>
      <Unknown index="722"/>
      <Unknown index="723"/>
      <Unknown index="724"/>
      <Unknown index="725"/>
      <Unknown index="726"/>
      <Unknown index="727"/>
      <Unknown index="728"/>
      <Unknown index="729"/>
      <Unknown index="730"/>
      <Unknown index="731"/>
      <Unknown index="732"/>
      <Unknown index="733"/>
      <Unknown index="734"/>
      <Unknown index="735"/>
      <Unknown index="736"/>
      <Unknown index="737"/>
      <Unknown index="738"/>
      <Unknown index="739"/>
      <Unknown index="740"/>
      <Unknown index="741"/>
      <Unknown index="742"/>
      <Unknown index="743"/>
      <Unknown index="744"/>
      <Unknown index="745"/>
      <Unknown index="746"/>
      <Unknown index="747"/>
      <Unknown index="748"/>
      <Unknown index="749"/>
      <Unknown index="750"/>
      <Unknown index="751"/>
      <Unknown index="752"/>
      <Unknown index="753"/>
      <Unknown index="754"/>
      <Unknown index="755"/>
      <Unknown index="756"/>
      <Unknown index="757"/>
      <Unknown index="758"/>
      <Unknown index="759"/>
      <Unknown index="760"/>
      <Unknown index="761"/>
      <Unknown index="762"/>
      <Unknown index="763"/>
      <Unknown index="764"/>
      <Unknown index="765"/>
      <Unknown index="766"/>
      <Unknown index="767"/>
      <Unknown index="768"/>
      <Unknown index="769"/>
      <Unknown index="770"/>
      <Unknown index="771"/>
      <Unknown index="772"/>
      <Unknown index="773"/>
      <Unknown index="774"/>
      <Unknown index="775"/>
      <Unknown index="776"/>
      <Unknown index="777"/>
      <Unknown index="778"/>
      <Unknown index="779"/>
      <Unknown index="780"/>
      <Unknown index="781"/>
      <Unknown index="782"/>
      <Unknown index="783"/>
      <Unknown index="784"/>
      <Unknown index="785"/>
      <Unknown index="786"/>
      <Unknown index="787"/>
      <Unknown index="788"/>
      <Unknown index="789"/>
      <Unknown index="790"/>
      <Unknown index="791"/>
      <Unknown index="792"/>
      <Unknown index="793"/>
      <Unknown index="794"/>
      <Unknown index="795"/>
      <Unknown index="796"/>
      <Unknown index="797"/>
      <Unknown index="798"/>
      <Unknown index="799"/>
      <Unknown index="800"/>
      <Unknown index="801"/>
      <Unknown index="802"/>
      <Unknown index="803"/>
      <Unknown index="804"/>
      <Unknown index="805"/>
      <Unknown index="806"/>
      <Unknown index="807"/>
      <Unknown index="808"/>
      <Unknown index="809"/>
      <Unknown index="810"/>
      <Unknown index="811"/>
      <Unknown index="812"/>
      <Unknown index="813"/>
      <Unknown index="814"/>
      <Unknown index="815"/>
      <Unknown index="816"/>
      <Unknown index="817"/>
      <Unknown index="818"/>
      <Unknown index="819"/>
      <Unknown index="820"/>
      <Unknown index="821"/>
      <Unknown index="822"/>
      <Unknown index="823"/>
      <Unknown index="824"/>
      <Unknown index="825"/>
      <Unknown index="826"/>
      <Unknown index="827"/>
      <Unknown index="828"/>
      <Unknown index="829"/>
      <Unknown index="830"/>
      <Unknown index="831"/>
      <Unknown index="832"/>
      <Unknown index="833"/>
      <Unknown index="834"/>
      <Unknown index="835"/>
      <Unknown index="836"/>
      <Unknown index="837"/>
      <Unknown index="838"/>
      <Unknown index="839"/>
      <Unknown index="840"/>
      <Unknown index="841"/>
      <Unknown index="842"/>
      <Unknown index="843"/>
      <Unknown index="844"/>
      <Unknown index="845"/>
      <Unknown index="846"/>
      <Unknown index="847"/>
      <Unknown index="848"/>
      <Unknown index="849"/>
      <Unknown index="850"/>
      <Unknown index="851"/>
      <Unknown index="852"/>
      <Unknown index="853"/>
      <Unknown index="854"/>
      <Unknown index="855"/>
      <Unknown index="856"/>
      <Unknown index="857"/>
      <Unknown index="858"/>
      <Unknown index="859"/>
      <Unknown index="860"/>
      <Unknown index="861"/>
      <Unknown index="862"/>
      <Unknown index="863"/>
      <Unknown index="864"/>
      <Unknown index="865"/>
      <Unknown index="866"/>
      <Unknown index="867"/>
      <Unknown index="868"/>
      <Unknown index="869"/>
      <Unknown index="870"/>
      <Unknown index="871"/>
      <Unknown index="872"/>
      <Unknown index="873"/>
      <Unknown index="874"/>
      <Unknown index="875"/>
      <Unknown index="876"/>
      <Unknown index="877"/>
      <Unknown index="878"/>
      <Unknown index="879"/>
      <Unknown index="880"/>
      <Unknown index="881"/>
      <Unknown index="882"/>
      <Unknown index="883"/>
      <Unknown index="884"/>
      <Unknown index="885"/>
      <Unknown index="886"/>
      <Unknown index="887"/>
      <Unknown index="888"/>
      <Unknown index="889"/>
      <Unknown index="890"/>
      <Unknown index="891"/>
      <Unknown index="892"/>
      <Unknown index="893"/>
      <Unknown index="894"/>
      <Unknown index="895"/>
      <Unknown index="896"/>
      <Unknown index="897"/>
      <Unknown index="898"/>
      <Unknown index="899"/>
      <Unknown index="900"/>
      <Unknown index="901"/>
      <Unknown index="902"/>
      <Unknown index="903"/>
      <Unknown index="904"/>
      <Unknown index="905"/>
      <Unknown index="906"/>
      <Unknown index="907"/>
      <Unknown index="908"/>
      <Unknown index="909"/>
      <Unknown index="910"/>
      <Unknown index="911"/>
      <Unknown index="912"/>
      <Unknown index="913"/>
      <Unknown index="914"/>
      <Unknown index="915"/>
      <Unknown index="916"/>
      <Unknown index="917"/>
      <Unknown index="918"/>
      <Unknown index="919"/>
      <Unknown index="920"/>
      <Unknown index="921"/>
      <Unknown index="922"/>
      <Unknown index="923"/>
      <Unknown index="924"/>
      <Unknown index="925"/>
      <Unknown index="926"/>
      <Unknown index="927"/>
      <Unknown index="928"/>
      <Unknown index="929"/>
      <Unknown index="930"/>
      <Unknown index="931"/>
      <Unknown index="932"/>
      <Unknown index="933"/>
      <Unknown index="934"/>
      <Unknown index="935"/>
      <Unknown index="936"/>
      <Unknown index="937"/>
      <Unknown index="938"/>
      <Unknown index="939"/>
      <Unknown index="940"/>
      <Unknown index="941"/>
      <Unknown index="942"/>
      <Unknown index="943"/>
      <Unknown index="944"/>
      <Unknown index="945"/>
      <Unknown index="946"/>
      <Unknown index="947"/>
      <Unknown index="948"/>
      <Unknown index="949"/>
      <Unknown index="950"/>
      <Unknown index="951"/>
      <Unknown index="952"/>
      <Unknown index="953"/>
      <Unknown index="954"/>
      <Unknown index="955"/>
      <Unknown index="956"/>
      <Unknown index="957"/>
      <Unknown index="958"/>
      <Unknown index="959"/>
      <Unknown index="960"/>
      <Unknown index="961"/>
      <Unknown index="962"/>
      <Unknown index="963"/>
      <Unknown index="964"/>
      <Unknown index="965"/>
      <Unknown index="966"/>
      <Unknown index="967"/>
      <Unknown index="968"/>
      <Unknown index="969"/>
      <Unknown index="970"/>
      <Unknown index="971"/>
      <Unknown index="972"/>
      <Unknown index="973"/>
      <Unknown index="974"/>
      <Unknown index="975"/>
      <Unknown index="976"/>
      <Unknown index="977"/>
      <Unknown index="978"/>
      <Unknown index="979"/>
      <Unknown index="980"/>
      <Unknown index="981"/>
      <Unknown index="982"/>
      <Unknown index="983"/>
      <Unknown index="984"/>
      <Unknown index="985"/>
      <Unknown index="986"/>
      <Unknown index="987"/>
      <Unknown index="988"/>
      <Unknown index="989"/>
      <Unknown index="990"/>
      <Unknown index="991"/>
      <Unknown index="992"/>
      <Unknown index="993"/>
      <Unknown index="994"/>
      <Unknown index="995"/>
      <Unknown index="996"/>
      <Unknown index="997"/>
      <Unknown index="998"/>
      <Unknown index="999"/>
      <Unknown index="1000"/>
      <Unknown index="1001"/>
      <Unknown index="1002"/>
      <Unknown index="1003"/>
      <Unknown index="1004"/>
      <Unknown index="1005"/>
      <Unknown index="1006"/>
      <Unknown index="1007"/>
      <Unknown index="1008"/>
      <Unknown index="1009"/>
      <Unknown index="1010"/>
      <Unknown index="1011"/>
      <Unknown index="1012"/>
      <Unknown index="1013"/>
      <Unknown index="1014"/>
      <Unknown index="1015"/>
      <Unknown index="1016"/>
      <Unknown index="1017"/>
      <Unknown index="1018"/>
      <Unknown index="1019"/>
      <Unknown index="1020"/>
      <Unknown index="1021"/>
      <Unknown index="1022"/>
      <Unknown index="1023"/>
      <Unknown index="1024"/>
      <Unknown index="1025"/>
      <Unknown index="1026"/>
      <Unknown index="1027"/>
      <Unknown index="1028"/>
      <Unknown index="1029"/>
      <Unknown index="1030"/>
      <Unknown index="1031"/>
      <Unknown index="1032"/>
      <Unknown index="1033"/>
      <Unknown index="1034"/>
      <Unknown index="1035"/>
      <Unknown index="1036"/>
      <Unknown index="1037"/>
      <Unknown index="1038"/>
      <Unknown index="1039"/>
      <Unknown index="1040"/>
      <Unknown index="1041"/>
      <Unknown index="1042"/>
      <Unknown index="1043"/>
      <Unknown index="1044"/>
      <Unknown index="1045"/>
      <Unknown index="1046"/>
      <Unknown index="1047"/>
      <Unknown index="1048"/>
      <Unknown index="1049"/>
      <Unknown index="1050"/>
      <Unknown index="1051"/>
      <Unknown index="1052"/>
      <Unknown index="1053"/>
      <Unknown index="1054"/>
      <Unknown index="1055"/>
      <Unknown index="1056"/>
      <Unknown index="1057"/>
      <Unknown index="1058"/>
      <Unknown index="1059"/>
      <Unknown index="1060"/>
      <Unknown index="1061"/>
      <Unknown index="1062"/>
      <Unknown index="1063"/>
      <Unknown index="1064"/>
      <Unknown index="1065"/>
      <Unknown index="1066"/>
      <Unknown index="1067"/>
      <Unknown index="1068"/>
      <Unknown index="1069"/>
      <Unknown index="1070"/>
      <Unknown index="1071"/>
      <Unknown index="1072"/>
      <Unknown index="1073"/>
      <Unknown index="1074"/>
      <Unknown index="1075"/>
      <Unknown index="1076"/>
      <Unknown index="1077"/>
      <Unknown index="1078"/>
      <Unknown index="1079"/>
      <Unknown index="1080"/>
      <Unknown index="1081"/>
      <Unknown index="1082"/>
      <Unknown index="1083"/>
      <Unknown index="1084"/>
      <Unknown index="1085"/>
      <Unknown index="1086"/>
      <Unknown index="1087"/>
      <Unknown index="1088"/>
      <Unknown index="1089"/>
      <Unknown index="1090"/>
      <Unknown index="1091"/>
      <Unknown index="1092"/>
      <Unknown index="1093"/>
      <Unknown index="1094"/>
      <Unknown index="1095"/>
      <Unknown index="1096"/>
      <Unknown index="1097"/>
      <Unknown index="1098"/>
      <Unknown index="1099"/>
      <Unknown index="1100"/>
      <Unknown index="1101"/>
      <Unknown index="1102"/>
      <Unknown index="1103"/>
      <Unknown index="1104"/>
      <Unknown index="1105"/>
      <Unknown index="1106"/>
      <Unknown index="1107"/>
      <Unknown index="1108"/>
      <Unknown index="1109"/>
      <Unknown index="1110"/>
      <Unknown index="1111"/>
      <Unknown index="1112"/>
      <Unknown index="1113"/>
      <Unknown index="1114"/>
      <Unknown index="1115"/>
      <Unknown index="1116"/>
      <Unknown index="1117"/>
      <Unknown index="1118"/>
      <Unknown index="1119"/>
      <Unknown index="1120"/>
      <Unknown index="1121"/>
      <Unknown index="1122"/>
      <Unknown index="1123"/>
      <Unknown index="1124"/>
      <Unknown index="1125"/>
      <Unknown index="1126"/>
      <Unknown index="1127"/>
      <Unknown index="1128"/>
      <Unknown index="1129"/>
      <Unknown index="1130"/>
      <Unknown index="1131"/>
      <Unknown index="1132"/>
      <Unknown index="1133"/>
      <Unknown index="1134"/>
      <Unknown index="1135"/>
      <Unknown index="1136"/>
      <Unknown index="1137"/>
      <Unknown index="1138"/>
      <Unknown index="1139"/>
      <Unknown index="1140"/>
      <Unknown index="1141"/>
      <Unknown index="1142"/>
      <Unknown index="1143"/>
      <Unknown index="1144"/>
      <Unknown index="1145"/>
      <Unknown index="1146"/>
      <Unknown index="1147"/>
      <Unknown index="1148"/>
      <Unknown index="1149"/>
      <Unknown index="1150"/>
      <Unknown index="1151"/>
      <Unknown index="1152"/>
      <Unknown index="1153"/>
      <Unknown index="1154"/>
      <Unknown index="1155"/>
      <Unknown index="1156"/>
      <Unknown index="1157"/>
      <Unknown index="1158"/>
      <Unknown index="1159"/>
      <Unknown index="1160"/>
      <Unknown index="1161"/>
      <Unknown index="1162"/>
      <Unknown index="1163"/>
      <Unknown index="1164"/>
      <Unknown index="1165"/>
      <Unknown index="1166"/>
      <Unknown index="1167"/>
      <Unknown index="1168"/>
      <Unknown index="1169"/>
      <Unknown index="1170"/>
      <Unknown index="1171"/>
      <Unknown index="1172"/>
      <Unknown index="1173"/>
      <Unknown index="1174"/>
      <Unknown index="1175"/>
      <Unknown index="1176"/>
      <Unknown index="1177"/>
      <Unknown index="1178"/>
      <Unknown index="1179"/>
      <Unknown index="1180"/>
      <Unknown index="1181"/>
      <Unknown index="1182"/>
      <Unknown index="1183"/>
      <Unknown index="1184"/>
      <Unknown index="1185"/>
      <Unknown index="1186"/>
      <Unknown index="1187"/>
      <Unknown index="1188"/>
      <Unknown index="1189"/>
      <Unknown index="1190"/>
      <Unknown index="1191"/>
      <Unknown index="1192"/>
      <Unknown index="1193"/>
      <Unknown index="1194"/>
      <Unknown index="1195"/>
      <Unknown index="1196"/>
      <Unknown index="1197"/>
      <Unknown index="1198"/>
      <Unknown index="1199"/>
      <Unknown index="1200"/>
      <Unknown index="1201"/>
      <Unknown index="1202"/>
      <Unknown index="1203"/>
      <Unknown index="1204"/>
      <Unknown index="1205"/>
      <Unknown index="1206"/>
      <Unknown index="1207"/>
      <Unknown index="1208"/>
      <Unknown index="1209"/>
      <Unknown index="1210"/>
      <Unknown index="1211"/>
      <Unknown index="1212"/>
      <Unknown index="1213"/>
      <Unknown index="1214"/>
      <Unknown index="1215"/>
      <Unknown index="1216"/>
      <Unknown index="1217"/>
      <Unknown index="1218"/>
      <Unknown index="1219"/>
      <Unknown index="1220"/>
      <Unknown index="1221"/>
      <Unknown index="1222"/>
      <Unknown index="1223"/>
      <Unknown index="1224"/>
      <Unknown index="1225"/>
      <Unknown index="1226"/>
      <Unknown index="1227"/>
      <Unknown index="1228"/>
      <Unknown index="1229"/>
      <Unknown index="1230"/>
      <Unknown index="1231"/>
      <Unknown index="1232"/>
      <Unknown index="1233"/>
      <Unknown index="1234"/>
      <Unknown index="1235"/>
      <Unknown index="1236"/>
      <Unknown index="1237"/>
      <Unknown index="1238"/>
      <Unknown index="1239"/>
      <Unknown index="1240"/>
      <Unknown index="1241"/>
      <Unknown index="1242"/>
      <Unknown index="1243"/>
      <Unknown index="1244"/>
      <Unknown index="1245"/>
      <Unknown index="1246"/>
      <Unknown index="1247"/>
      <Unknown index="1248"/>
      <Unknown index="1249"/>
      <Unknown index="1250"/>
      <Unknown index="1251"/>
      <Unknown index="1252"/>
      <Unknown index="1253"/>
      <Unknown index="1254"/>
      <Unknown index="1255"/>
      <Unknown index="1256"/>
      <Unknown index="1257"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
