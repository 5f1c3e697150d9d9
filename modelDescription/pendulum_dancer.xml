<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="r2r_pendulum_dancer" guid="{3220a3cb-c7db-e760-2047-a1bea4c78f5c}" description="The dancer_line with a pendulum dancer: the roll below the two idlers on a horizontal 0.3 m arm about a pivot to its right (180 degree wrap at rest), idler with a load cell, rewinder (LINES.md §2, §6); the thesis&apos;s web and rolls, span lengths from the geometry" generationTool="r2r-web 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="15">
  <ModelExchange modelIdentifier="r2r_pendulum_dancer" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="r2r_pendulum_dancer" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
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
    <Unit name="kg">
      <BaseUnit kg="1"/>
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
    <ScalarVariable name="gravity" valueReference="13" causality="parameter" variability="fixed" initial="exact" description="gravity acts on the dancers (m_g*g along the guide)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="string_model" valueReference="14" causality="parameter" variability="fixed" initial="exact" description="string discretisation: 0 the grid of n intervals per span, 1 K sine modes per span on the span&apos;s length (docs/model.md, The modal string)">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="K" valueReference="15" causality="parameter" variability="fixed" initial="exact" description="sine modes per span of the modal string (string_model = 1)">
      <Integer min="1" max="200" start="8"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="web.E" valueReference="16" causality="parameter" variability="fixed" initial="exact" description="Young&apos;s modulus of the web">
      <Real unit="Pa" min="0" start="117000000000"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="web.h" valueReference="17" causality="parameter" variability="fixed" initial="exact" description="web thickness">
      <Real unit="m" min="0" start="0.000275"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="web.b" valueReference="18" causality="parameter" variability="fixed" initial="exact" description="web width">
      <Real unit="m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="web.rho" valueReference="19" causality="parameter" variability="fixed" initial="exact" description="web density">
      <Real unit="kg/m3" min="0" start="8190"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="web.D" valueReference="20" causality="parameter" variability="fixed" initial="exact" description="Kelvin-Voigt material damping of the web">
      <Real unit="N.s" min="0" start="100"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="web.d" valueReference="21" causality="parameter" variability="fixed" initial="exact" description="transverse air damping of the web">
      <Real unit="N.s/m2" min="0" start="0"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="web.sigma_break" valueReference="22" causality="parameter" variability="fixed" initial="exact" description="breaking stress of the web: a span whose transmitted tension reaches sigma_break*A breaks (LINES.md §5)">
      <Real unit="Pa" min="0" start="400000000"/>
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
      <Real unit="m" start="0.8"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="idler1.y" valueReference="38" causality="parameter" variability="fixed" initial="exact" description="y of the roll&apos;s centre (y up; a dancer&apos;s: at q = 0)">
      <Real unit="m" start="0.6"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="dancer.R0" valueReference="39" causality="parameter" variability="fixed" initial="exact" description="radius">
      <Real unit="m" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="dancer.e" valueReference="40" causality="parameter" variability="fixed" initial="exact" description="eccentricity (out-of-roundness) of the roll">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="dancer.C" valueReference="41" causality="parameter" variability="tunable" initial="exact" description="Coulomb friction torque">
      <Real unit="N.m" min="0" start="0.004"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="dancer.b_v" valueReference="42" causality="parameter" variability="tunable" initial="exact" description="viscous friction coefficient">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="dancer.J_roll" valueReference="43" causality="parameter" variability="fixed" initial="exact" description="moment of inertia">
      <Real unit="kg.m2" min="0" start="0.002"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="dancer.x" valueReference="44" causality="parameter" variability="fixed" initial="exact" description="x of the roll&apos;s centre (a dancer&apos;s: at q = 0) in the schematic&apos;s plane">
      <Real unit="m" start="0.888"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="dancer.y" valueReference="45" causality="parameter" variability="fixed" initial="exact" description="y of the roll&apos;s centre (y up; a dancer&apos;s: at q = 0)">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="dancer.J_arm" valueReference="46" causality="parameter" variability="fixed" initial="exact" description="inertia of the pendulum dancer about its pivot, roll included">
      <Real unit="kg.m2" min="0" start="0.2"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="dancer.pivot_x" valueReference="47" causality="parameter" variability="fixed" initial="exact" description="x of the pendulum&apos;s pivot">
      <Real unit="m" start="1.188"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="dancer.pivot_y" valueReference="48" causality="parameter" variability="fixed" initial="exact" description="y of the pendulum&apos;s pivot">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="dancer.k_d" valueReference="49" causality="parameter" variability="tunable" initial="exact" description="dancer spring stiffness about the pivot">
      <Real unit="N.m/rad" min="0" start="0"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="dancer.q_0" valueReference="50" causality="parameter" variability="tunable" initial="exact" description="the spring&apos;s free angle">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="dancer.c_d" valueReference="51" causality="parameter" variability="tunable" initial="exact" description="dancer damper about the pivot">
      <Real unit="N.m.s/rad" min="0" start="4.5"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="dancer.m_g" valueReference="52" causality="parameter" variability="fixed" initial="exact" description="the mass gravity acts on (default M for a linear dancer, 0 for a pendulum)">
      <Real unit="kg" min="0" start="1.5"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="dancer.q_min" valueReference="53" causality="parameter" variability="fixed" initial="exact" description="lower end stop of the arm&apos;s angle">
      <Real unit="rad" start="-0.15"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="dancer.q_max" valueReference="54" causality="parameter" variability="fixed" initial="exact" description="upper end stop of the arm&apos;s angle">
      <Real unit="rad" start="0.15"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="dancer.q_init" valueReference="55" causality="parameter" variability="fixed" initial="exact" description="start angle of the arm from rest, between the stops">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="idler2.R0" valueReference="56" causality="parameter" variability="fixed" initial="exact" description="radius">
      <Real unit="m" min="0" start="0.038"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="idler2.e" valueReference="57" causality="parameter" variability="fixed" initial="exact" description="eccentricity (out-of-roundness) of the roll">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="idler2.C" valueReference="58" causality="parameter" variability="tunable" initial="exact" description="Coulomb friction torque">
      <Real unit="N.m" min="0" start="0.004"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="idler2.b_v" valueReference="59" causality="parameter" variability="tunable" initial="exact" description="viscous friction coefficient">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="idler2.J_roll" valueReference="60" causality="parameter" variability="fixed" initial="exact" description="moment of inertia">
      <Real unit="kg.m2" min="0" start="0.001"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="idler2.x" valueReference="61" causality="parameter" variability="fixed" initial="exact" description="x of the roll&apos;s centre (a dancer&apos;s: at q = 0) in the schematic&apos;s plane">
      <Real unit="m" start="0.976"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="idler2.y" valueReference="62" causality="parameter" variability="fixed" initial="exact" description="y of the roll&apos;s centre (y up; a dancer&apos;s: at q = 0)">
      <Real unit="m" start="0.6"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="idler2.load_cell_angle" valueReference="63" causality="parameter" variability="fixed" initial="exact" description="the load cell&apos;s measuring axis, degrees from the x axis">
      <Real unit="deg" start="-45"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="idler2.tau_lc" valueReference="64" causality="parameter" variability="fixed" initial="exact" description="first-order lag of the load cell and its amplifier (0: none)">
      <Real unit="s" min="0" start="0.005"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="rewinder.R0" valueReference="65" causality="parameter" variability="fixed" initial="exact" description="initial radius">
      <Real unit="m" min="0" start="0.04"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="rewinder.e" valueReference="66" causality="parameter" variability="fixed" initial="exact" description="eccentricity (out-of-roundness) of the roll">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="rewinder.C" valueReference="67" causality="parameter" variability="tunable" initial="exact" description="Coulomb friction torque">
      <Real unit="N.m" min="0" start="0.004"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="rewinder.b_v" valueReference="68" causality="parameter" variability="tunable" initial="exact" description="viscous friction coefficient">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="rewinder.Rc" valueReference="69" causality="parameter" variability="fixed" initial="exact" description="core radius">
      <Real unit="m" min="0" start="0.04"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="rewinder.rho_r" valueReference="70" causality="parameter" variability="fixed" initial="exact" description="core density">
      <Real unit="kg/m3" min="0" start="8050"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="rewinder.W" valueReference="71" causality="parameter" variability="fixed" initial="exact" description="roll width">
      <Real unit="m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="rewinder.x" valueReference="72" causality="parameter" variability="fixed" initial="exact" description="x of the roll&apos;s centre (a dancer&apos;s: at q = 0) in the schematic&apos;s plane">
      <Real unit="m" start="1.776"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="rewinder.y" valueReference="73" causality="parameter" variability="fixed" initial="exact" description="y of the roll&apos;s centre (y up; a dancer&apos;s: at q = 0)">
      <Real unit="m" start="0.45"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="span[1].L" valueReference="74" causality="parameter" variability="fixed" initial="exact" description="free length of the span">
      <Real unit="m" min="0" start="0.8061984867264389"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="span[1].a0" valueReference="75" causality="parameter" variability="fixed" initial="exact" description="initial displacement amplitude a0*sin(a0_mode*pi*x/L)">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="span[1].a0_mode" valueReference="76" causality="parameter" variability="fixed" initial="exact" description="mode number of the initial displacement">
      <Integer min="1" start="1"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="span[1].b0" valueReference="77" causality="parameter" variability="fixed" initial="exact" description="initial velocity amplitude b0*exp(x/L)*sin(pi*x/L)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="span[1].g_v" valueReference="78" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the transport speed (downstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="span[1].g_c" valueReference="79" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the wave speed (downstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="span[1].g_v_up" valueReference="80" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the transport speed (upstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="span[1].g_c_up" valueReference="81" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the wave speed (upstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="span[1].x_probe" valueReference="82" causality="parameter" variability="tunable" initial="exact" description="position of the movable displacement sensor, fraction of L">
      <Real unit="1" min="0" max="1" start="0.5"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="span[2].L" valueReference="83" causality="parameter" variability="fixed" initial="exact" description="free length of the span">
      <Real unit="m" min="0" start="0.6"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="span[2].a0" valueReference="84" causality="parameter" variability="fixed" initial="exact" description="initial displacement amplitude a0*sin(a0_mode*pi*x/L)">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="span[2].a0_mode" valueReference="85" causality="parameter" variability="fixed" initial="exact" description="mode number of the initial displacement">
      <Integer min="1" start="1"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="span[2].b0" valueReference="86" causality="parameter" variability="fixed" initial="exact" description="initial velocity amplitude b0*exp(x/L)*sin(pi*x/L)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="span[2].g_v" valueReference="87" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the transport speed (downstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="span[2].g_c" valueReference="88" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the wave speed (downstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="span[2].g_v_up" valueReference="89" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the transport speed (upstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="span[2].g_c_up" valueReference="90" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the wave speed (upstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="span[2].x_probe" valueReference="91" causality="parameter" variability="tunable" initial="exact" description="position of the movable displacement sensor, fraction of L">
      <Real unit="1" min="0" max="1" start="0.5"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="span[3].L" valueReference="92" causality="parameter" variability="fixed" initial="exact" description="free length of the span">
      <Real unit="m" min="0" start="0.6"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="span[3].a0" valueReference="93" causality="parameter" variability="fixed" initial="exact" description="initial displacement amplitude a0*sin(a0_mode*pi*x/L)">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="span[3].a0_mode" valueReference="94" causality="parameter" variability="fixed" initial="exact" description="mode number of the initial displacement">
      <Integer min="1" start="1"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="span[3].b0" valueReference="95" causality="parameter" variability="fixed" initial="exact" description="initial velocity amplitude b0*exp(x/L)*sin(pi*x/L)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="span[3].g_v" valueReference="96" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the transport speed (downstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="span[3].g_c" valueReference="97" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the wave speed (downstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="span[3].g_v_up" valueReference="98" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the transport speed (upstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="span[3].g_c_up" valueReference="99" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the wave speed (upstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="span[3].x_probe" valueReference="100" causality="parameter" variability="tunable" initial="exact" description="position of the movable displacement sensor, fraction of L">
      <Real unit="1" min="0" max="1" start="0.5"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="span[4].L" valueReference="101" causality="parameter" variability="fixed" initial="exact" description="free length of the span">
      <Real unit="m" min="0" start="0.813938572620809"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="span[4].a0" valueReference="102" causality="parameter" variability="fixed" initial="exact" description="initial displacement amplitude a0*sin(a0_mode*pi*x/L)">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="span[4].a0_mode" valueReference="103" causality="parameter" variability="fixed" initial="exact" description="mode number of the initial displacement">
      <Integer min="1" start="1"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="span[4].b0" valueReference="104" causality="parameter" variability="fixed" initial="exact" description="initial velocity amplitude b0*exp(x/L)*sin(pi*x/L)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="span[4].g_v" valueReference="105" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the transport speed (downstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="span[4].g_c" valueReference="106" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the wave speed (downstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="span[4].g_v_up" valueReference="107" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the transport speed (upstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="span[4].g_c_up" valueReference="108" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the wave speed (upstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="span[4].x_probe" valueReference="109" causality="parameter" variability="tunable" initial="exact" description="position of the movable displacement sensor, fraction of L">
      <Real unit="1" min="0" max="1" start="0.5"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="unwinder.tau" valueReference="110" causality="input" variability="continuous" description="motor torque (control_mode = 0; ignored with control_mode = 1)">
      <Real unit="N.m" start="-4.5"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="rewinder.tau" valueReference="111" causality="input" variability="continuous" description="motor torque (control_mode = 0; ignored with control_mode = 1)">
      <Real unit="N.m" start="1.2"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="span[1].disturbance" valueReference="112" causality="input" variability="continuous" description="transverse displacement imposed at the span&apos;s upstream end">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="span[2].disturbance" valueReference="113" causality="input" variability="continuous" description="transverse displacement imposed at the span&apos;s upstream end">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="span[3].disturbance" valueReference="114" causality="input" variability="continuous" description="transverse displacement imposed at the span&apos;s upstream end">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="span[4].disturbance" valueReference="115" causality="input" variability="continuous" description="transverse displacement imposed at the span&apos;s upstream end">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="v_ref" valueReference="116" causality="input" variability="continuous" description="speed set-point (control_mode = 1) or prescribed speed (r2r_coupled = false)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="span[1].disturbance_rate" valueReference="117" causality="input" variability="continuous" description="rate of the disturbance, added to its input derivative (for Model Exchange, which has none)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="span[2].disturbance_rate" valueReference="118" causality="input" variability="continuous" description="rate of the disturbance, added to its input derivative (for Model Exchange, which has none)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="span[3].disturbance_rate" valueReference="119" causality="input" variability="continuous" description="rate of the disturbance, added to its input derivative (for Model Exchange, which has none)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="span[4].disturbance_rate" valueReference="120" causality="input" variability="continuous" description="rate of the disturbance, added to its input derivative (for Model Exchange, which has none)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="v_ref_rate" valueReference="121" causality="input" variability="continuous" description="rate of v_ref, added to its input derivative (for Model Exchange, which has none): the speed law&apos;s feed-forward and the prescribed acceleration">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="dancer.tau" valueReference="122" causality="input" variability="continuous" description="loading torque on the pendulum dancer&apos;s arm about its pivot, ccw positive; starts at the torque that holds the dancer at q_init under T_init">
      <Real unit="N.m" start="13.585499999999996"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="span[1].T" valueReference="123" causality="output" variability="continuous" initial="calculated" description="transmitted tension">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="span[1].v" valueReference="124" causality="output" variability="continuous" initial="calculated" description="transport speed">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="span[1].v_star" valueReference="125" causality="output" variability="continuous" initial="calculated" description="dimensionless speed abs(v)/max(c, 1e-9 m/s); &gt;= 1 is supercritical">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="span[1].w_25" valueReference="126" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.25 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="span[1].w_50" valueReference="127" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.5 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="span[1].w_75" valueReference="128" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.75 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="span[1].w_probe" valueReference="129" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = x_probe*L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="span[1].w_50_rel" valueReference="130" causality="output" variability="continuous" initial="calculated" description="mid-span displacement relative to the chord between the contact points">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="span[1].E" valueReference="131" causality="output" variability="continuous" initial="calculated" description="vibration energy of the span">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="span[1].f1" valueReference="132" causality="output" variability="continuous" initial="calculated" description="first natural frequency at the current v, T (0 when slack or supercritical)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="span[1].slack" valueReference="133" causality="output" variability="discrete" initial="calculated" description="true while the span carries no tension">
      <Boolean/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="span[1].broken" valueReference="134" causality="output" variability="discrete" initial="calculated" description="true once the span has broken (its tension reached web.sigma_break*A): it carries no tension from then on; only fmi2Reset undoes it">
      <Boolean/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="span[2].T" valueReference="135" causality="output" variability="continuous" initial="calculated" description="transmitted tension">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="span[2].v" valueReference="136" causality="output" variability="continuous" initial="calculated" description="transport speed">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="span[2].v_star" valueReference="137" causality="output" variability="continuous" initial="calculated" description="dimensionless speed abs(v)/max(c, 1e-9 m/s); &gt;= 1 is supercritical">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="span[2].w_25" valueReference="138" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.25 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="span[2].w_50" valueReference="139" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.5 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="span[2].w_75" valueReference="140" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.75 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="span[2].w_probe" valueReference="141" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = x_probe*L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="span[2].w_50_rel" valueReference="142" causality="output" variability="continuous" initial="calculated" description="mid-span displacement relative to the chord between the contact points">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="span[2].E" valueReference="143" causality="output" variability="continuous" initial="calculated" description="vibration energy of the span">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="span[2].f1" valueReference="144" causality="output" variability="continuous" initial="calculated" description="first natural frequency at the current v, T (0 when slack or supercritical)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="span[2].slack" valueReference="145" causality="output" variability="discrete" initial="calculated" description="true while the span carries no tension">
      <Boolean/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="span[2].broken" valueReference="146" causality="output" variability="discrete" initial="calculated" description="true once the span has broken (its tension reached web.sigma_break*A): it carries no tension from then on; only fmi2Reset undoes it">
      <Boolean/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="span[3].T" valueReference="147" causality="output" variability="continuous" initial="calculated" description="transmitted tension">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="span[3].v" valueReference="148" causality="output" variability="continuous" initial="calculated" description="transport speed">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="span[3].v_star" valueReference="149" causality="output" variability="continuous" initial="calculated" description="dimensionless speed abs(v)/max(c, 1e-9 m/s); &gt;= 1 is supercritical">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="span[3].w_25" valueReference="150" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.25 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="span[3].w_50" valueReference="151" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.5 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="span[3].w_75" valueReference="152" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.75 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="span[3].w_probe" valueReference="153" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = x_probe*L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="span[3].w_50_rel" valueReference="154" causality="output" variability="continuous" initial="calculated" description="mid-span displacement relative to the chord between the contact points">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="span[3].E" valueReference="155" causality="output" variability="continuous" initial="calculated" description="vibration energy of the span">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="span[3].f1" valueReference="156" causality="output" variability="continuous" initial="calculated" description="first natural frequency at the current v, T (0 when slack or supercritical)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="span[3].slack" valueReference="157" causality="output" variability="discrete" initial="calculated" description="true while the span carries no tension">
      <Boolean/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="span[3].broken" valueReference="158" causality="output" variability="discrete" initial="calculated" description="true once the span has broken (its tension reached web.sigma_break*A): it carries no tension from then on; only fmi2Reset undoes it">
      <Boolean/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="span[4].T" valueReference="159" causality="output" variability="continuous" initial="calculated" description="transmitted tension">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="span[4].v" valueReference="160" causality="output" variability="continuous" initial="calculated" description="transport speed">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="span[4].v_star" valueReference="161" causality="output" variability="continuous" initial="calculated" description="dimensionless speed abs(v)/max(c, 1e-9 m/s); &gt;= 1 is supercritical">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="span[4].w_25" valueReference="162" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.25 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="span[4].w_50" valueReference="163" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.5 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="span[4].w_75" valueReference="164" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.75 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="span[4].w_probe" valueReference="165" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = x_probe*L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="span[4].w_50_rel" valueReference="166" causality="output" variability="continuous" initial="calculated" description="mid-span displacement relative to the chord between the contact points">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="span[4].E" valueReference="167" causality="output" variability="continuous" initial="calculated" description="vibration energy of the span">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="span[4].f1" valueReference="168" causality="output" variability="continuous" initial="calculated" description="first natural frequency at the current v, T (0 when slack or supercritical)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="span[4].slack" valueReference="169" causality="output" variability="discrete" initial="calculated" description="true while the span carries no tension">
      <Boolean/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="span[4].broken" valueReference="170" causality="output" variability="discrete" initial="calculated" description="true once the span has broken (its tension reached web.sigma_break*A): it carries no tension from then on; only fmi2Reset undoes it">
      <Boolean/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="unwinder.omega" valueReference="171" causality="output" variability="continuous" initial="calculated" description="angular speed">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="unwinder.theta" valueReference="172" causality="output" variability="continuous" initial="calculated" description="angle turned since the start">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="unwinder.R" valueReference="173" causality="output" variability="continuous" initial="calculated" description="radius">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="unwinder.J" valueReference="174" causality="output" variability="continuous" initial="calculated" description="moment of inertia">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="unwinder.V" valueReference="175" causality="output" variability="continuous" initial="calculated" description="surface speed R*omega">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="unwinder.tau_motor" valueReference="176" causality="output" variability="continuous" initial="calculated" description="motor torque actually applied">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="idler1.omega" valueReference="177" causality="output" variability="continuous" initial="calculated" description="angular speed">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="idler1.theta" valueReference="178" causality="output" variability="continuous" initial="calculated" description="angle turned since the start">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="idler1.R" valueReference="179" causality="output" variability="continuous" initial="calculated" description="radius">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="idler1.J" valueReference="180" causality="output" variability="continuous" initial="calculated" description="moment of inertia">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="idler1.V" valueReference="181" causality="output" variability="continuous" initial="calculated" description="surface speed R*omega">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="dancer.omega" valueReference="182" causality="output" variability="continuous" initial="calculated" description="angular speed">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="dancer.theta" valueReference="183" causality="output" variability="continuous" initial="calculated" description="angle turned since the start">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="dancer.R" valueReference="184" causality="output" variability="continuous" initial="calculated" description="radius">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="dancer.J" valueReference="185" causality="output" variability="continuous" initial="calculated" description="moment of inertia">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="dancer.V" valueReference="186" causality="output" variability="continuous" initial="calculated" description="surface speed R*omega">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="idler2.omega" valueReference="187" causality="output" variability="continuous" initial="calculated" description="angular speed">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="idler2.theta" valueReference="188" causality="output" variability="continuous" initial="calculated" description="angle turned since the start">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="idler2.R" valueReference="189" causality="output" variability="continuous" initial="calculated" description="radius">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="idler2.J" valueReference="190" causality="output" variability="continuous" initial="calculated" description="moment of inertia">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="idler2.V" valueReference="191" causality="output" variability="continuous" initial="calculated" description="surface speed R*omega">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="rewinder.omega" valueReference="192" causality="output" variability="continuous" initial="calculated" description="angular speed">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="rewinder.theta" valueReference="193" causality="output" variability="continuous" initial="calculated" description="angle turned since the start">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="rewinder.R" valueReference="194" causality="output" variability="continuous" initial="calculated" description="radius">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="rewinder.J" valueReference="195" causality="output" variability="continuous" initial="calculated" description="moment of inertia">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="rewinder.V" valueReference="196" causality="output" variability="continuous" initial="calculated" description="surface speed R*omega">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="rewinder.tau_motor" valueReference="197" causality="output" variability="continuous" initial="calculated" description="motor torque actually applied">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="dancer.q" valueReference="198" causality="output" variability="continuous" initial="calculated" description="angle of the dancer&apos;s arm from rest, ccw positive">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 199 -->
    <ScalarVariable name="dancer.qdot" valueReference="199" causality="output" variability="continuous" initial="calculated" description="angular speed of the dancer&apos;s arm">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 200 -->
    <ScalarVariable name="dancer.F_web" valueReference="200" causality="output" variability="continuous" initial="calculated" description="the web&apos;s torque on the arm about its pivot (F_web . dc/dq)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 201 -->
    <ScalarVariable name="dancer.at_stop" valueReference="201" causality="output" variability="discrete" initial="calculated" description="-1 held at the stop q_min, 0 free, +1 held at q_max">
      <Integer min="-1" max="1"/>
    </ScalarVariable>
    <!-- 202 -->
    <ScalarVariable name="idler2.F_x" valueReference="202" causality="output" variability="continuous" initial="calculated" description="x component of the web&apos;s force on the roll">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 203 -->
    <ScalarVariable name="idler2.F_y" valueReference="203" causality="output" variability="continuous" initial="calculated" description="y component of the web&apos;s force on the roll">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 204 -->
    <ScalarVariable name="idler2.F_lc" valueReference="204" causality="output" variability="continuous" initial="calculated" description="the web&apos;s force along the load cell&apos;s axis (load_cell_angle), after its lag tau_lc">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 205 -->
    <ScalarVariable name="idler2.T_ind" valueReference="205" causality="output" variability="continuous" initial="calculated" description="the tension an indicator calibrated for equal tensions shows: F_lc/|(d_out - d_in).a|">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 206 -->
    <ScalarVariable name="state.unwinder.theta" valueReference="206" causality="local" variability="continuous" initial="calculated" description="angle of roll unwinder (MODEL.md §4)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 207 -->
    <ScalarVariable name="state.unwinder.Omega" valueReference="207" causality="local" variability="continuous" initial="calculated" description="angular speed of roll unwinder (MODEL.md §4)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 208 -->
    <ScalarVariable name="state.idler1.theta" valueReference="208" causality="local" variability="continuous" initial="calculated" description="angle of roll idler1 (MODEL.md §4)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 209 -->
    <ScalarVariable name="state.idler1.Omega" valueReference="209" causality="local" variability="continuous" initial="calculated" description="angular speed of roll idler1 (MODEL.md §4)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 210 -->
    <ScalarVariable name="state.dancer.theta" valueReference="210" causality="local" variability="continuous" initial="calculated" description="angle of roll dancer (MODEL.md §4)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 211 -->
    <ScalarVariable name="state.dancer.Omega" valueReference="211" causality="local" variability="continuous" initial="calculated" description="angular speed of roll dancer (MODEL.md §4)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 212 -->
    <ScalarVariable name="state.idler2.theta" valueReference="212" causality="local" variability="continuous" initial="calculated" description="angle of roll idler2 (MODEL.md §4)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 213 -->
    <ScalarVariable name="state.idler2.Omega" valueReference="213" causality="local" variability="continuous" initial="calculated" description="angular speed of roll idler2 (MODEL.md §4)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 214 -->
    <ScalarVariable name="state.rewinder.theta" valueReference="214" causality="local" variability="continuous" initial="calculated" description="angle of roll rewinder (MODEL.md §4)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 215 -->
    <ScalarVariable name="state.rewinder.Omega" valueReference="215" causality="local" variability="continuous" initial="calculated" description="angular speed of roll rewinder (MODEL.md §4)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 216 -->
    <ScalarVariable name="state.span[1].T_elastic" valueReference="216" causality="local" variability="continuous" initial="calculated" description="elastic tension of span[1] (MODEL.md §4)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 217 -->
    <ScalarVariable name="state.span[2].T_elastic" valueReference="217" causality="local" variability="continuous" initial="calculated" description="elastic tension of span[2] (MODEL.md §4)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 218 -->
    <ScalarVariable name="state.span[3].T_elastic" valueReference="218" causality="local" variability="continuous" initial="calculated" description="elastic tension of span[3] (MODEL.md §4)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 219 -->
    <ScalarVariable name="state.span[4].T_elastic" valueReference="219" causality="local" variability="continuous" initial="calculated" description="elastic tension of span[4] (MODEL.md §4)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 220 -->
    <ScalarVariable name="state.span[1].w[1]" valueReference="220" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 1">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 221 -->
    <ScalarVariable name="state.span[1].w[2]" valueReference="221" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 2">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 222 -->
    <ScalarVariable name="state.span[1].w[3]" valueReference="222" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 3">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 223 -->
    <ScalarVariable name="state.span[1].w[4]" valueReference="223" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 4">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 224 -->
    <ScalarVariable name="state.span[1].w[5]" valueReference="224" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 5">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 225 -->
    <ScalarVariable name="state.span[1].w[6]" valueReference="225" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 6">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 226 -->
    <ScalarVariable name="state.span[1].w[7]" valueReference="226" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 7">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 227 -->
    <ScalarVariable name="state.span[1].w[8]" valueReference="227" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 8">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 228 -->
    <ScalarVariable name="state.span[1].w[9]" valueReference="228" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 9">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 229 -->
    <ScalarVariable name="state.span[1].w[10]" valueReference="229" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 10">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 230 -->
    <ScalarVariable name="state.span[1].w[11]" valueReference="230" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 11">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 231 -->
    <ScalarVariable name="state.span[1].w[12]" valueReference="231" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 12">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 232 -->
    <ScalarVariable name="state.span[1].w[13]" valueReference="232" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 13">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 233 -->
    <ScalarVariable name="state.span[1].w[14]" valueReference="233" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 14">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 234 -->
    <ScalarVariable name="state.span[1].w[15]" valueReference="234" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 15">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 235 -->
    <ScalarVariable name="state.span[1].w[16]" valueReference="235" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 16">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 236 -->
    <ScalarVariable name="state.span[1].w[17]" valueReference="236" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 17">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 237 -->
    <ScalarVariable name="state.span[1].w[18]" valueReference="237" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 18">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 238 -->
    <ScalarVariable name="state.span[1].w[19]" valueReference="238" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 19">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 239 -->
    <ScalarVariable name="state.span[1].w[20]" valueReference="239" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 20">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 240 -->
    <ScalarVariable name="state.span[1].w[21]" valueReference="240" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 21">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 241 -->
    <ScalarVariable name="state.span[1].w[22]" valueReference="241" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 22">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 242 -->
    <ScalarVariable name="state.span[1].w[23]" valueReference="242" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 23">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 243 -->
    <ScalarVariable name="state.span[1].w[24]" valueReference="243" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 24">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 244 -->
    <ScalarVariable name="state.span[1].w[25]" valueReference="244" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 25">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 245 -->
    <ScalarVariable name="state.span[1].w[26]" valueReference="245" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 26">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 246 -->
    <ScalarVariable name="state.span[1].w[27]" valueReference="246" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 27">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 247 -->
    <ScalarVariable name="state.span[1].w[28]" valueReference="247" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 28">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 248 -->
    <ScalarVariable name="state.span[1].w[29]" valueReference="248" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 29">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 249 -->
    <ScalarVariable name="state.span[1].w[30]" valueReference="249" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 30">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 250 -->
    <ScalarVariable name="state.span[1].w[31]" valueReference="250" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 31">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 251 -->
    <ScalarVariable name="state.span[1].w[32]" valueReference="251" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 32">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 252 -->
    <ScalarVariable name="state.span[1].w[33]" valueReference="252" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 33">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 253 -->
    <ScalarVariable name="state.span[1].w[34]" valueReference="253" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 34">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 254 -->
    <ScalarVariable name="state.span[1].w[35]" valueReference="254" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 35">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 255 -->
    <ScalarVariable name="state.span[1].w[36]" valueReference="255" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 36">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 256 -->
    <ScalarVariable name="state.span[1].w[37]" valueReference="256" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 37">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 257 -->
    <ScalarVariable name="state.span[1].w[38]" valueReference="257" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 38">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 258 -->
    <ScalarVariable name="state.span[1].w[39]" valueReference="258" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 39">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 259 -->
    <ScalarVariable name="state.span[1].w[40]" valueReference="259" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 40">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 260 -->
    <ScalarVariable name="state.span[1].w[41]" valueReference="260" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 41">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 261 -->
    <ScalarVariable name="state.span[1].w[42]" valueReference="261" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 42">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 262 -->
    <ScalarVariable name="state.span[1].w[43]" valueReference="262" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 43">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 263 -->
    <ScalarVariable name="state.span[1].w[44]" valueReference="263" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 44">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 264 -->
    <ScalarVariable name="state.span[1].w[45]" valueReference="264" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 45">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 265 -->
    <ScalarVariable name="state.span[1].w[46]" valueReference="265" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 46">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 266 -->
    <ScalarVariable name="state.span[1].w[47]" valueReference="266" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 47">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 267 -->
    <ScalarVariable name="state.span[1].w[48]" valueReference="267" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 48">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 268 -->
    <ScalarVariable name="state.span[1].w[49]" valueReference="268" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 49">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 269 -->
    <ScalarVariable name="state.span[1].wdot[1]" valueReference="269" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 1">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 270 -->
    <ScalarVariable name="state.span[1].wdot[2]" valueReference="270" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 2">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 271 -->
    <ScalarVariable name="state.span[1].wdot[3]" valueReference="271" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 3">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 272 -->
    <ScalarVariable name="state.span[1].wdot[4]" valueReference="272" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 4">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 273 -->
    <ScalarVariable name="state.span[1].wdot[5]" valueReference="273" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 5">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 274 -->
    <ScalarVariable name="state.span[1].wdot[6]" valueReference="274" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 6">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 275 -->
    <ScalarVariable name="state.span[1].wdot[7]" valueReference="275" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 7">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 276 -->
    <ScalarVariable name="state.span[1].wdot[8]" valueReference="276" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 8">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 277 -->
    <ScalarVariable name="state.span[1].wdot[9]" valueReference="277" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 9">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 278 -->
    <ScalarVariable name="state.span[1].wdot[10]" valueReference="278" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 10">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 279 -->
    <ScalarVariable name="state.span[1].wdot[11]" valueReference="279" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 11">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 280 -->
    <ScalarVariable name="state.span[1].wdot[12]" valueReference="280" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 12">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 281 -->
    <ScalarVariable name="state.span[1].wdot[13]" valueReference="281" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 13">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 282 -->
    <ScalarVariable name="state.span[1].wdot[14]" valueReference="282" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 14">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 283 -->
    <ScalarVariable name="state.span[1].wdot[15]" valueReference="283" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 15">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 284 -->
    <ScalarVariable name="state.span[1].wdot[16]" valueReference="284" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 16">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 285 -->
    <ScalarVariable name="state.span[1].wdot[17]" valueReference="285" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 17">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 286 -->
    <ScalarVariable name="state.span[1].wdot[18]" valueReference="286" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 18">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 287 -->
    <ScalarVariable name="state.span[1].wdot[19]" valueReference="287" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 19">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 288 -->
    <ScalarVariable name="state.span[1].wdot[20]" valueReference="288" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 20">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 289 -->
    <ScalarVariable name="state.span[1].wdot[21]" valueReference="289" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 21">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 290 -->
    <ScalarVariable name="state.span[1].wdot[22]" valueReference="290" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 22">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 291 -->
    <ScalarVariable name="state.span[1].wdot[23]" valueReference="291" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 23">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 292 -->
    <ScalarVariable name="state.span[1].wdot[24]" valueReference="292" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 24">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 293 -->
    <ScalarVariable name="state.span[1].wdot[25]" valueReference="293" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 25">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 294 -->
    <ScalarVariable name="state.span[1].wdot[26]" valueReference="294" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 26">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 295 -->
    <ScalarVariable name="state.span[1].wdot[27]" valueReference="295" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 27">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 296 -->
    <ScalarVariable name="state.span[1].wdot[28]" valueReference="296" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 28">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 297 -->
    <ScalarVariable name="state.span[1].wdot[29]" valueReference="297" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 29">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 298 -->
    <ScalarVariable name="state.span[1].wdot[30]" valueReference="298" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 30">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 299 -->
    <ScalarVariable name="state.span[1].wdot[31]" valueReference="299" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 31">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 300 -->
    <ScalarVariable name="state.span[1].wdot[32]" valueReference="300" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 32">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 301 -->
    <ScalarVariable name="state.span[1].wdot[33]" valueReference="301" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 33">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 302 -->
    <ScalarVariable name="state.span[1].wdot[34]" valueReference="302" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 34">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 303 -->
    <ScalarVariable name="state.span[1].wdot[35]" valueReference="303" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 35">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 304 -->
    <ScalarVariable name="state.span[1].wdot[36]" valueReference="304" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 36">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 305 -->
    <ScalarVariable name="state.span[1].wdot[37]" valueReference="305" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 37">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 306 -->
    <ScalarVariable name="state.span[1].wdot[38]" valueReference="306" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 38">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 307 -->
    <ScalarVariable name="state.span[1].wdot[39]" valueReference="307" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 39">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 308 -->
    <ScalarVariable name="state.span[1].wdot[40]" valueReference="308" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 40">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 309 -->
    <ScalarVariable name="state.span[1].wdot[41]" valueReference="309" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 41">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 310 -->
    <ScalarVariable name="state.span[1].wdot[42]" valueReference="310" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 42">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 311 -->
    <ScalarVariable name="state.span[1].wdot[43]" valueReference="311" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 43">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 312 -->
    <ScalarVariable name="state.span[1].wdot[44]" valueReference="312" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 44">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 313 -->
    <ScalarVariable name="state.span[1].wdot[45]" valueReference="313" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 45">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 314 -->
    <ScalarVariable name="state.span[1].wdot[46]" valueReference="314" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 46">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 315 -->
    <ScalarVariable name="state.span[1].wdot[47]" valueReference="315" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 47">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 316 -->
    <ScalarVariable name="state.span[1].wdot[48]" valueReference="316" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 48">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 317 -->
    <ScalarVariable name="state.span[1].wdot[49]" valueReference="317" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 49">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 318 -->
    <ScalarVariable name="state.span[2].w[1]" valueReference="318" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 1">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 319 -->
    <ScalarVariable name="state.span[2].w[2]" valueReference="319" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 2">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 320 -->
    <ScalarVariable name="state.span[2].w[3]" valueReference="320" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 3">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 321 -->
    <ScalarVariable name="state.span[2].w[4]" valueReference="321" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 4">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 322 -->
    <ScalarVariable name="state.span[2].w[5]" valueReference="322" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 5">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 323 -->
    <ScalarVariable name="state.span[2].w[6]" valueReference="323" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 6">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 324 -->
    <ScalarVariable name="state.span[2].w[7]" valueReference="324" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 7">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 325 -->
    <ScalarVariable name="state.span[2].w[8]" valueReference="325" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 8">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 326 -->
    <ScalarVariable name="state.span[2].w[9]" valueReference="326" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 9">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 327 -->
    <ScalarVariable name="state.span[2].w[10]" valueReference="327" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 10">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 328 -->
    <ScalarVariable name="state.span[2].w[11]" valueReference="328" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 11">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 329 -->
    <ScalarVariable name="state.span[2].w[12]" valueReference="329" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 12">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 330 -->
    <ScalarVariable name="state.span[2].w[13]" valueReference="330" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 13">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 331 -->
    <ScalarVariable name="state.span[2].w[14]" valueReference="331" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 14">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 332 -->
    <ScalarVariable name="state.span[2].w[15]" valueReference="332" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 15">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 333 -->
    <ScalarVariable name="state.span[2].w[16]" valueReference="333" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 16">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 334 -->
    <ScalarVariable name="state.span[2].w[17]" valueReference="334" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 17">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 335 -->
    <ScalarVariable name="state.span[2].w[18]" valueReference="335" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 18">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 336 -->
    <ScalarVariable name="state.span[2].w[19]" valueReference="336" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 19">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 337 -->
    <ScalarVariable name="state.span[2].w[20]" valueReference="337" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 20">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 338 -->
    <ScalarVariable name="state.span[2].w[21]" valueReference="338" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 21">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 339 -->
    <ScalarVariable name="state.span[2].w[22]" valueReference="339" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 22">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 340 -->
    <ScalarVariable name="state.span[2].w[23]" valueReference="340" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 23">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 341 -->
    <ScalarVariable name="state.span[2].w[24]" valueReference="341" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 24">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 342 -->
    <ScalarVariable name="state.span[2].w[25]" valueReference="342" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 25">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 343 -->
    <ScalarVariable name="state.span[2].w[26]" valueReference="343" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 26">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 344 -->
    <ScalarVariable name="state.span[2].w[27]" valueReference="344" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 27">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 345 -->
    <ScalarVariable name="state.span[2].w[28]" valueReference="345" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 28">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 346 -->
    <ScalarVariable name="state.span[2].w[29]" valueReference="346" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 29">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 347 -->
    <ScalarVariable name="state.span[2].w[30]" valueReference="347" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 30">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 348 -->
    <ScalarVariable name="state.span[2].w[31]" valueReference="348" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 31">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 349 -->
    <ScalarVariable name="state.span[2].w[32]" valueReference="349" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 32">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 350 -->
    <ScalarVariable name="state.span[2].w[33]" valueReference="350" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 33">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 351 -->
    <ScalarVariable name="state.span[2].w[34]" valueReference="351" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 34">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 352 -->
    <ScalarVariable name="state.span[2].w[35]" valueReference="352" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 35">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 353 -->
    <ScalarVariable name="state.span[2].w[36]" valueReference="353" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 36">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 354 -->
    <ScalarVariable name="state.span[2].w[37]" valueReference="354" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 37">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 355 -->
    <ScalarVariable name="state.span[2].w[38]" valueReference="355" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 38">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 356 -->
    <ScalarVariable name="state.span[2].w[39]" valueReference="356" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 39">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 357 -->
    <ScalarVariable name="state.span[2].w[40]" valueReference="357" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 40">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 358 -->
    <ScalarVariable name="state.span[2].w[41]" valueReference="358" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 41">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 359 -->
    <ScalarVariable name="state.span[2].w[42]" valueReference="359" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 42">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 360 -->
    <ScalarVariable name="state.span[2].w[43]" valueReference="360" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 43">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 361 -->
    <ScalarVariable name="state.span[2].w[44]" valueReference="361" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 44">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 362 -->
    <ScalarVariable name="state.span[2].w[45]" valueReference="362" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 45">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 363 -->
    <ScalarVariable name="state.span[2].w[46]" valueReference="363" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 46">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 364 -->
    <ScalarVariable name="state.span[2].w[47]" valueReference="364" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 47">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 365 -->
    <ScalarVariable name="state.span[2].w[48]" valueReference="365" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 48">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 366 -->
    <ScalarVariable name="state.span[2].w[49]" valueReference="366" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 49">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 367 -->
    <ScalarVariable name="state.span[2].wdot[1]" valueReference="367" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 1">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 368 -->
    <ScalarVariable name="state.span[2].wdot[2]" valueReference="368" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 2">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 369 -->
    <ScalarVariable name="state.span[2].wdot[3]" valueReference="369" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 3">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 370 -->
    <ScalarVariable name="state.span[2].wdot[4]" valueReference="370" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 4">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 371 -->
    <ScalarVariable name="state.span[2].wdot[5]" valueReference="371" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 5">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 372 -->
    <ScalarVariable name="state.span[2].wdot[6]" valueReference="372" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 6">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 373 -->
    <ScalarVariable name="state.span[2].wdot[7]" valueReference="373" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 7">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 374 -->
    <ScalarVariable name="state.span[2].wdot[8]" valueReference="374" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 8">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 375 -->
    <ScalarVariable name="state.span[2].wdot[9]" valueReference="375" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 9">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 376 -->
    <ScalarVariable name="state.span[2].wdot[10]" valueReference="376" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 10">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 377 -->
    <ScalarVariable name="state.span[2].wdot[11]" valueReference="377" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 11">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 378 -->
    <ScalarVariable name="state.span[2].wdot[12]" valueReference="378" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 12">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 379 -->
    <ScalarVariable name="state.span[2].wdot[13]" valueReference="379" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 13">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 380 -->
    <ScalarVariable name="state.span[2].wdot[14]" valueReference="380" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 14">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 381 -->
    <ScalarVariable name="state.span[2].wdot[15]" valueReference="381" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 15">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 382 -->
    <ScalarVariable name="state.span[2].wdot[16]" valueReference="382" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 16">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 383 -->
    <ScalarVariable name="state.span[2].wdot[17]" valueReference="383" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 17">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 384 -->
    <ScalarVariable name="state.span[2].wdot[18]" valueReference="384" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 18">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 385 -->
    <ScalarVariable name="state.span[2].wdot[19]" valueReference="385" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 19">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 386 -->
    <ScalarVariable name="state.span[2].wdot[20]" valueReference="386" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 20">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 387 -->
    <ScalarVariable name="state.span[2].wdot[21]" valueReference="387" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 21">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 388 -->
    <ScalarVariable name="state.span[2].wdot[22]" valueReference="388" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 22">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 389 -->
    <ScalarVariable name="state.span[2].wdot[23]" valueReference="389" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 23">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 390 -->
    <ScalarVariable name="state.span[2].wdot[24]" valueReference="390" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 24">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 391 -->
    <ScalarVariable name="state.span[2].wdot[25]" valueReference="391" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 25">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 392 -->
    <ScalarVariable name="state.span[2].wdot[26]" valueReference="392" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 26">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 393 -->
    <ScalarVariable name="state.span[2].wdot[27]" valueReference="393" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 27">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 394 -->
    <ScalarVariable name="state.span[2].wdot[28]" valueReference="394" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 28">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 395 -->
    <ScalarVariable name="state.span[2].wdot[29]" valueReference="395" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 29">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 396 -->
    <ScalarVariable name="state.span[2].wdot[30]" valueReference="396" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 30">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 397 -->
    <ScalarVariable name="state.span[2].wdot[31]" valueReference="397" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 31">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 398 -->
    <ScalarVariable name="state.span[2].wdot[32]" valueReference="398" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 32">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 399 -->
    <ScalarVariable name="state.span[2].wdot[33]" valueReference="399" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 33">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 400 -->
    <ScalarVariable name="state.span[2].wdot[34]" valueReference="400" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 34">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 401 -->
    <ScalarVariable name="state.span[2].wdot[35]" valueReference="401" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 35">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 402 -->
    <ScalarVariable name="state.span[2].wdot[36]" valueReference="402" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 36">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 403 -->
    <ScalarVariable name="state.span[2].wdot[37]" valueReference="403" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 37">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 404 -->
    <ScalarVariable name="state.span[2].wdot[38]" valueReference="404" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 38">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 405 -->
    <ScalarVariable name="state.span[2].wdot[39]" valueReference="405" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 39">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 406 -->
    <ScalarVariable name="state.span[2].wdot[40]" valueReference="406" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 40">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 407 -->
    <ScalarVariable name="state.span[2].wdot[41]" valueReference="407" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 41">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 408 -->
    <ScalarVariable name="state.span[2].wdot[42]" valueReference="408" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 42">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 409 -->
    <ScalarVariable name="state.span[2].wdot[43]" valueReference="409" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 43">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 410 -->
    <ScalarVariable name="state.span[2].wdot[44]" valueReference="410" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 44">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 411 -->
    <ScalarVariable name="state.span[2].wdot[45]" valueReference="411" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 45">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 412 -->
    <ScalarVariable name="state.span[2].wdot[46]" valueReference="412" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 46">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 413 -->
    <ScalarVariable name="state.span[2].wdot[47]" valueReference="413" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 47">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 414 -->
    <ScalarVariable name="state.span[2].wdot[48]" valueReference="414" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 48">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 415 -->
    <ScalarVariable name="state.span[2].wdot[49]" valueReference="415" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 49">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 416 -->
    <ScalarVariable name="state.span[3].w[1]" valueReference="416" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 1">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 417 -->
    <ScalarVariable name="state.span[3].w[2]" valueReference="417" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 2">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 418 -->
    <ScalarVariable name="state.span[3].w[3]" valueReference="418" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 3">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 419 -->
    <ScalarVariable name="state.span[3].w[4]" valueReference="419" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 4">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 420 -->
    <ScalarVariable name="state.span[3].w[5]" valueReference="420" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 5">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 421 -->
    <ScalarVariable name="state.span[3].w[6]" valueReference="421" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 6">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 422 -->
    <ScalarVariable name="state.span[3].w[7]" valueReference="422" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 7">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 423 -->
    <ScalarVariable name="state.span[3].w[8]" valueReference="423" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 8">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 424 -->
    <ScalarVariable name="state.span[3].w[9]" valueReference="424" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 9">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 425 -->
    <ScalarVariable name="state.span[3].w[10]" valueReference="425" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 10">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 426 -->
    <ScalarVariable name="state.span[3].w[11]" valueReference="426" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 11">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 427 -->
    <ScalarVariable name="state.span[3].w[12]" valueReference="427" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 12">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 428 -->
    <ScalarVariable name="state.span[3].w[13]" valueReference="428" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 13">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 429 -->
    <ScalarVariable name="state.span[3].w[14]" valueReference="429" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 14">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 430 -->
    <ScalarVariable name="state.span[3].w[15]" valueReference="430" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 15">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 431 -->
    <ScalarVariable name="state.span[3].w[16]" valueReference="431" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 16">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 432 -->
    <ScalarVariable name="state.span[3].w[17]" valueReference="432" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 17">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 433 -->
    <ScalarVariable name="state.span[3].w[18]" valueReference="433" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 18">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 434 -->
    <ScalarVariable name="state.span[3].w[19]" valueReference="434" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 19">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 435 -->
    <ScalarVariable name="state.span[3].w[20]" valueReference="435" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 20">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 436 -->
    <ScalarVariable name="state.span[3].w[21]" valueReference="436" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 21">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 437 -->
    <ScalarVariable name="state.span[3].w[22]" valueReference="437" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 22">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 438 -->
    <ScalarVariable name="state.span[3].w[23]" valueReference="438" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 23">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 439 -->
    <ScalarVariable name="state.span[3].w[24]" valueReference="439" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 24">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 440 -->
    <ScalarVariable name="state.span[3].w[25]" valueReference="440" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 25">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 441 -->
    <ScalarVariable name="state.span[3].w[26]" valueReference="441" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 26">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 442 -->
    <ScalarVariable name="state.span[3].w[27]" valueReference="442" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 27">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 443 -->
    <ScalarVariable name="state.span[3].w[28]" valueReference="443" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 28">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 444 -->
    <ScalarVariable name="state.span[3].w[29]" valueReference="444" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 29">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 445 -->
    <ScalarVariable name="state.span[3].w[30]" valueReference="445" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 30">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 446 -->
    <ScalarVariable name="state.span[3].w[31]" valueReference="446" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 31">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 447 -->
    <ScalarVariable name="state.span[3].w[32]" valueReference="447" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 32">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 448 -->
    <ScalarVariable name="state.span[3].w[33]" valueReference="448" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 33">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 449 -->
    <ScalarVariable name="state.span[3].w[34]" valueReference="449" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 34">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 450 -->
    <ScalarVariable name="state.span[3].w[35]" valueReference="450" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 35">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 451 -->
    <ScalarVariable name="state.span[3].w[36]" valueReference="451" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 36">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 452 -->
    <ScalarVariable name="state.span[3].w[37]" valueReference="452" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 37">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 453 -->
    <ScalarVariable name="state.span[3].w[38]" valueReference="453" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 38">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 454 -->
    <ScalarVariable name="state.span[3].w[39]" valueReference="454" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 39">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 455 -->
    <ScalarVariable name="state.span[3].w[40]" valueReference="455" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 40">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 456 -->
    <ScalarVariable name="state.span[3].w[41]" valueReference="456" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 41">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 457 -->
    <ScalarVariable name="state.span[3].w[42]" valueReference="457" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 42">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 458 -->
    <ScalarVariable name="state.span[3].w[43]" valueReference="458" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 43">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 459 -->
    <ScalarVariable name="state.span[3].w[44]" valueReference="459" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 44">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 460 -->
    <ScalarVariable name="state.span[3].w[45]" valueReference="460" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 45">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 461 -->
    <ScalarVariable name="state.span[3].w[46]" valueReference="461" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 46">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 462 -->
    <ScalarVariable name="state.span[3].w[47]" valueReference="462" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 47">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 463 -->
    <ScalarVariable name="state.span[3].w[48]" valueReference="463" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 48">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 464 -->
    <ScalarVariable name="state.span[3].w[49]" valueReference="464" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[3] at grid node 49">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 465 -->
    <ScalarVariable name="state.span[3].wdot[1]" valueReference="465" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 1">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 466 -->
    <ScalarVariable name="state.span[3].wdot[2]" valueReference="466" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 2">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 467 -->
    <ScalarVariable name="state.span[3].wdot[3]" valueReference="467" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 3">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 468 -->
    <ScalarVariable name="state.span[3].wdot[4]" valueReference="468" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 4">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 469 -->
    <ScalarVariable name="state.span[3].wdot[5]" valueReference="469" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 5">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 470 -->
    <ScalarVariable name="state.span[3].wdot[6]" valueReference="470" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 6">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 471 -->
    <ScalarVariable name="state.span[3].wdot[7]" valueReference="471" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 7">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 472 -->
    <ScalarVariable name="state.span[3].wdot[8]" valueReference="472" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 8">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 473 -->
    <ScalarVariable name="state.span[3].wdot[9]" valueReference="473" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 9">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 474 -->
    <ScalarVariable name="state.span[3].wdot[10]" valueReference="474" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 10">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 475 -->
    <ScalarVariable name="state.span[3].wdot[11]" valueReference="475" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 11">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 476 -->
    <ScalarVariable name="state.span[3].wdot[12]" valueReference="476" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 12">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 477 -->
    <ScalarVariable name="state.span[3].wdot[13]" valueReference="477" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 13">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 478 -->
    <ScalarVariable name="state.span[3].wdot[14]" valueReference="478" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 14">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 479 -->
    <ScalarVariable name="state.span[3].wdot[15]" valueReference="479" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 15">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 480 -->
    <ScalarVariable name="state.span[3].wdot[16]" valueReference="480" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 16">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 481 -->
    <ScalarVariable name="state.span[3].wdot[17]" valueReference="481" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 17">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 482 -->
    <ScalarVariable name="state.span[3].wdot[18]" valueReference="482" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 18">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 483 -->
    <ScalarVariable name="state.span[3].wdot[19]" valueReference="483" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 19">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 484 -->
    <ScalarVariable name="state.span[3].wdot[20]" valueReference="484" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 20">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 485 -->
    <ScalarVariable name="state.span[3].wdot[21]" valueReference="485" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 21">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 486 -->
    <ScalarVariable name="state.span[3].wdot[22]" valueReference="486" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 22">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 487 -->
    <ScalarVariable name="state.span[3].wdot[23]" valueReference="487" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 23">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 488 -->
    <ScalarVariable name="state.span[3].wdot[24]" valueReference="488" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 24">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 489 -->
    <ScalarVariable name="state.span[3].wdot[25]" valueReference="489" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 25">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 490 -->
    <ScalarVariable name="state.span[3].wdot[26]" valueReference="490" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 26">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 491 -->
    <ScalarVariable name="state.span[3].wdot[27]" valueReference="491" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 27">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 492 -->
    <ScalarVariable name="state.span[3].wdot[28]" valueReference="492" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 28">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 493 -->
    <ScalarVariable name="state.span[3].wdot[29]" valueReference="493" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 29">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 494 -->
    <ScalarVariable name="state.span[3].wdot[30]" valueReference="494" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 30">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 495 -->
    <ScalarVariable name="state.span[3].wdot[31]" valueReference="495" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 31">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 496 -->
    <ScalarVariable name="state.span[3].wdot[32]" valueReference="496" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 32">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 497 -->
    <ScalarVariable name="state.span[3].wdot[33]" valueReference="497" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 33">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 498 -->
    <ScalarVariable name="state.span[3].wdot[34]" valueReference="498" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 34">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 499 -->
    <ScalarVariable name="state.span[3].wdot[35]" valueReference="499" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 35">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 500 -->
    <ScalarVariable name="state.span[3].wdot[36]" valueReference="500" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 36">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 501 -->
    <ScalarVariable name="state.span[3].wdot[37]" valueReference="501" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 37">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 502 -->
    <ScalarVariable name="state.span[3].wdot[38]" valueReference="502" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 38">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 503 -->
    <ScalarVariable name="state.span[3].wdot[39]" valueReference="503" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 39">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 504 -->
    <ScalarVariable name="state.span[3].wdot[40]" valueReference="504" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 40">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 505 -->
    <ScalarVariable name="state.span[3].wdot[41]" valueReference="505" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 41">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 506 -->
    <ScalarVariable name="state.span[3].wdot[42]" valueReference="506" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 42">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 507 -->
    <ScalarVariable name="state.span[3].wdot[43]" valueReference="507" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 43">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 508 -->
    <ScalarVariable name="state.span[3].wdot[44]" valueReference="508" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 44">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 509 -->
    <ScalarVariable name="state.span[3].wdot[45]" valueReference="509" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 45">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 510 -->
    <ScalarVariable name="state.span[3].wdot[46]" valueReference="510" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 46">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 511 -->
    <ScalarVariable name="state.span[3].wdot[47]" valueReference="511" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 47">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 512 -->
    <ScalarVariable name="state.span[3].wdot[48]" valueReference="512" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 48">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 513 -->
    <ScalarVariable name="state.span[3].wdot[49]" valueReference="513" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[3] at grid node 49">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 514 -->
    <ScalarVariable name="state.span[4].w[1]" valueReference="514" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 1">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 515 -->
    <ScalarVariable name="state.span[4].w[2]" valueReference="515" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 2">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 516 -->
    <ScalarVariable name="state.span[4].w[3]" valueReference="516" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 3">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 517 -->
    <ScalarVariable name="state.span[4].w[4]" valueReference="517" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 4">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 518 -->
    <ScalarVariable name="state.span[4].w[5]" valueReference="518" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 5">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 519 -->
    <ScalarVariable name="state.span[4].w[6]" valueReference="519" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 6">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 520 -->
    <ScalarVariable name="state.span[4].w[7]" valueReference="520" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 7">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 521 -->
    <ScalarVariable name="state.span[4].w[8]" valueReference="521" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 8">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 522 -->
    <ScalarVariable name="state.span[4].w[9]" valueReference="522" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 9">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 523 -->
    <ScalarVariable name="state.span[4].w[10]" valueReference="523" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 10">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 524 -->
    <ScalarVariable name="state.span[4].w[11]" valueReference="524" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 11">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 525 -->
    <ScalarVariable name="state.span[4].w[12]" valueReference="525" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 12">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 526 -->
    <ScalarVariable name="state.span[4].w[13]" valueReference="526" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 13">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 527 -->
    <ScalarVariable name="state.span[4].w[14]" valueReference="527" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 14">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 528 -->
    <ScalarVariable name="state.span[4].w[15]" valueReference="528" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 15">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 529 -->
    <ScalarVariable name="state.span[4].w[16]" valueReference="529" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 16">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 530 -->
    <ScalarVariable name="state.span[4].w[17]" valueReference="530" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 17">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 531 -->
    <ScalarVariable name="state.span[4].w[18]" valueReference="531" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 18">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 532 -->
    <ScalarVariable name="state.span[4].w[19]" valueReference="532" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 19">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 533 -->
    <ScalarVariable name="state.span[4].w[20]" valueReference="533" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 20">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 534 -->
    <ScalarVariable name="state.span[4].w[21]" valueReference="534" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 21">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 535 -->
    <ScalarVariable name="state.span[4].w[22]" valueReference="535" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 22">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 536 -->
    <ScalarVariable name="state.span[4].w[23]" valueReference="536" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 23">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 537 -->
    <ScalarVariable name="state.span[4].w[24]" valueReference="537" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 24">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 538 -->
    <ScalarVariable name="state.span[4].w[25]" valueReference="538" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 25">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 539 -->
    <ScalarVariable name="state.span[4].w[26]" valueReference="539" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 26">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 540 -->
    <ScalarVariable name="state.span[4].w[27]" valueReference="540" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 27">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 541 -->
    <ScalarVariable name="state.span[4].w[28]" valueReference="541" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 28">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 542 -->
    <ScalarVariable name="state.span[4].w[29]" valueReference="542" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 29">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 543 -->
    <ScalarVariable name="state.span[4].w[30]" valueReference="543" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 30">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 544 -->
    <ScalarVariable name="state.span[4].w[31]" valueReference="544" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 31">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 545 -->
    <ScalarVariable name="state.span[4].w[32]" valueReference="545" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 32">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 546 -->
    <ScalarVariable name="state.span[4].w[33]" valueReference="546" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 33">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 547 -->
    <ScalarVariable name="state.span[4].w[34]" valueReference="547" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 34">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 548 -->
    <ScalarVariable name="state.span[4].w[35]" valueReference="548" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 35">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 549 -->
    <ScalarVariable name="state.span[4].w[36]" valueReference="549" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 36">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 550 -->
    <ScalarVariable name="state.span[4].w[37]" valueReference="550" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 37">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 551 -->
    <ScalarVariable name="state.span[4].w[38]" valueReference="551" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 38">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 552 -->
    <ScalarVariable name="state.span[4].w[39]" valueReference="552" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 39">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 553 -->
    <ScalarVariable name="state.span[4].w[40]" valueReference="553" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 40">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 554 -->
    <ScalarVariable name="state.span[4].w[41]" valueReference="554" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 41">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 555 -->
    <ScalarVariable name="state.span[4].w[42]" valueReference="555" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 42">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 556 -->
    <ScalarVariable name="state.span[4].w[43]" valueReference="556" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 43">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 557 -->
    <ScalarVariable name="state.span[4].w[44]" valueReference="557" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 44">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 558 -->
    <ScalarVariable name="state.span[4].w[45]" valueReference="558" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 45">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 559 -->
    <ScalarVariable name="state.span[4].w[46]" valueReference="559" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 46">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 560 -->
    <ScalarVariable name="state.span[4].w[47]" valueReference="560" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 47">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 561 -->
    <ScalarVariable name="state.span[4].w[48]" valueReference="561" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 48">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 562 -->
    <ScalarVariable name="state.span[4].w[49]" valueReference="562" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[4] at grid node 49">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 563 -->
    <ScalarVariable name="state.span[4].wdot[1]" valueReference="563" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 1">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 564 -->
    <ScalarVariable name="state.span[4].wdot[2]" valueReference="564" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 2">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 565 -->
    <ScalarVariable name="state.span[4].wdot[3]" valueReference="565" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 3">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 566 -->
    <ScalarVariable name="state.span[4].wdot[4]" valueReference="566" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 4">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 567 -->
    <ScalarVariable name="state.span[4].wdot[5]" valueReference="567" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 5">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 568 -->
    <ScalarVariable name="state.span[4].wdot[6]" valueReference="568" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 6">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 569 -->
    <ScalarVariable name="state.span[4].wdot[7]" valueReference="569" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 7">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 570 -->
    <ScalarVariable name="state.span[4].wdot[8]" valueReference="570" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 8">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 571 -->
    <ScalarVariable name="state.span[4].wdot[9]" valueReference="571" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 9">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 572 -->
    <ScalarVariable name="state.span[4].wdot[10]" valueReference="572" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 10">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 573 -->
    <ScalarVariable name="state.span[4].wdot[11]" valueReference="573" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 11">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 574 -->
    <ScalarVariable name="state.span[4].wdot[12]" valueReference="574" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 12">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 575 -->
    <ScalarVariable name="state.span[4].wdot[13]" valueReference="575" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 13">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 576 -->
    <ScalarVariable name="state.span[4].wdot[14]" valueReference="576" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 14">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 577 -->
    <ScalarVariable name="state.span[4].wdot[15]" valueReference="577" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 15">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 578 -->
    <ScalarVariable name="state.span[4].wdot[16]" valueReference="578" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 16">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 579 -->
    <ScalarVariable name="state.span[4].wdot[17]" valueReference="579" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 17">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 580 -->
    <ScalarVariable name="state.span[4].wdot[18]" valueReference="580" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 18">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 581 -->
    <ScalarVariable name="state.span[4].wdot[19]" valueReference="581" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 19">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 582 -->
    <ScalarVariable name="state.span[4].wdot[20]" valueReference="582" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 20">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 583 -->
    <ScalarVariable name="state.span[4].wdot[21]" valueReference="583" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 21">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 584 -->
    <ScalarVariable name="state.span[4].wdot[22]" valueReference="584" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 22">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 585 -->
    <ScalarVariable name="state.span[4].wdot[23]" valueReference="585" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 23">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 586 -->
    <ScalarVariable name="state.span[4].wdot[24]" valueReference="586" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 24">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 587 -->
    <ScalarVariable name="state.span[4].wdot[25]" valueReference="587" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 25">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 588 -->
    <ScalarVariable name="state.span[4].wdot[26]" valueReference="588" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 26">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 589 -->
    <ScalarVariable name="state.span[4].wdot[27]" valueReference="589" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 27">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 590 -->
    <ScalarVariable name="state.span[4].wdot[28]" valueReference="590" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 28">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 591 -->
    <ScalarVariable name="state.span[4].wdot[29]" valueReference="591" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 29">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 592 -->
    <ScalarVariable name="state.span[4].wdot[30]" valueReference="592" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 30">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 593 -->
    <ScalarVariable name="state.span[4].wdot[31]" valueReference="593" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 31">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 594 -->
    <ScalarVariable name="state.span[4].wdot[32]" valueReference="594" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 32">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 595 -->
    <ScalarVariable name="state.span[4].wdot[33]" valueReference="595" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 33">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 596 -->
    <ScalarVariable name="state.span[4].wdot[34]" valueReference="596" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 34">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 597 -->
    <ScalarVariable name="state.span[4].wdot[35]" valueReference="597" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 35">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 598 -->
    <ScalarVariable name="state.span[4].wdot[36]" valueReference="598" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 36">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 599 -->
    <ScalarVariable name="state.span[4].wdot[37]" valueReference="599" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 37">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 600 -->
    <ScalarVariable name="state.span[4].wdot[38]" valueReference="600" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 38">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 601 -->
    <ScalarVariable name="state.span[4].wdot[39]" valueReference="601" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 39">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 602 -->
    <ScalarVariable name="state.span[4].wdot[40]" valueReference="602" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 40">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 603 -->
    <ScalarVariable name="state.span[4].wdot[41]" valueReference="603" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 41">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 604 -->
    <ScalarVariable name="state.span[4].wdot[42]" valueReference="604" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 42">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 605 -->
    <ScalarVariable name="state.span[4].wdot[43]" valueReference="605" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 43">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 606 -->
    <ScalarVariable name="state.span[4].wdot[44]" valueReference="606" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 44">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 607 -->
    <ScalarVariable name="state.span[4].wdot[45]" valueReference="607" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 45">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 608 -->
    <ScalarVariable name="state.span[4].wdot[46]" valueReference="608" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 46">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 609 -->
    <ScalarVariable name="state.span[4].wdot[47]" valueReference="609" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 47">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 610 -->
    <ScalarVariable name="state.span[4].wdot[48]" valueReference="610" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 48">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 611 -->
    <ScalarVariable name="state.span[4].wdot[49]" valueReference="611" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[4] at grid node 49">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 612 -->
    <ScalarVariable name="state.dancer.q" valueReference="612" causality="local" variability="continuous" initial="calculated" description="arm angle of the pendulum dancer on roll dancer (LINES.md §2)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 613 -->
    <ScalarVariable name="state.dancer.qdot" valueReference="613" causality="local" variability="continuous" initial="calculated" description="arm angular speed of the pendulum dancer on roll dancer">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 614 -->
    <ScalarVariable name="state.idler2.F_lc" valueReference="614" causality="local" variability="continuous" initial="calculated" description="lagged force of the load cell on idler2 (LINES.md §4)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 615 -->
    <ScalarVariable name="der(state.unwinder.theta)" valueReference="615" causality="local" variability="continuous" initial="calculated" description="time derivative of state.unwinder.theta">
      <Real unit="rad/s" derivative="206"/>
    </ScalarVariable>
    <!-- 616 -->
    <ScalarVariable name="der(state.unwinder.Omega)" valueReference="616" causality="local" variability="continuous" initial="calculated" description="time derivative of state.unwinder.Omega">
      <Real unit="rad/s2" derivative="207"/>
    </ScalarVariable>
    <!-- 617 -->
    <ScalarVariable name="der(state.idler1.theta)" valueReference="617" causality="local" variability="continuous" initial="calculated" description="time derivative of state.idler1.theta">
      <Real unit="rad/s" derivative="208"/>
    </ScalarVariable>
    <!-- 618 -->
    <ScalarVariable name="der(state.idler1.Omega)" valueReference="618" causality="local" variability="continuous" initial="calculated" description="time derivative of state.idler1.Omega">
      <Real unit="rad/s2" derivative="209"/>
    </ScalarVariable>
    <!-- 619 -->
    <ScalarVariable name="der(state.dancer.theta)" valueReference="619" causality="local" variability="continuous" initial="calculated" description="time derivative of state.dancer.theta">
      <Real unit="rad/s" derivative="210"/>
    </ScalarVariable>
    <!-- 620 -->
    <ScalarVariable name="der(state.dancer.Omega)" valueReference="620" causality="local" variability="continuous" initial="calculated" description="time derivative of state.dancer.Omega">
      <Real unit="rad/s2" derivative="211"/>
    </ScalarVariable>
    <!-- 621 -->
    <ScalarVariable name="der(state.idler2.theta)" valueReference="621" causality="local" variability="continuous" initial="calculated" description="time derivative of state.idler2.theta">
      <Real unit="rad/s" derivative="212"/>
    </ScalarVariable>
    <!-- 622 -->
    <ScalarVariable name="der(state.idler2.Omega)" valueReference="622" causality="local" variability="continuous" initial="calculated" description="time derivative of state.idler2.Omega">
      <Real unit="rad/s2" derivative="213"/>
    </ScalarVariable>
    <!-- 623 -->
    <ScalarVariable name="der(state.rewinder.theta)" valueReference="623" causality="local" variability="continuous" initial="calculated" description="time derivative of state.rewinder.theta">
      <Real unit="rad/s" derivative="214"/>
    </ScalarVariable>
    <!-- 624 -->
    <ScalarVariable name="der(state.rewinder.Omega)" valueReference="624" causality="local" variability="continuous" initial="calculated" description="time derivative of state.rewinder.Omega">
      <Real unit="rad/s2" derivative="215"/>
    </ScalarVariable>
    <!-- 625 -->
    <ScalarVariable name="der(state.span[1].T_elastic)" valueReference="625" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].T_elastic">
      <Real unit="N/s" derivative="216"/>
    </ScalarVariable>
    <!-- 626 -->
    <ScalarVariable name="der(state.span[2].T_elastic)" valueReference="626" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].T_elastic">
      <Real unit="N/s" derivative="217"/>
    </ScalarVariable>
    <!-- 627 -->
    <ScalarVariable name="der(state.span[3].T_elastic)" valueReference="627" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].T_elastic">
      <Real unit="N/s" derivative="218"/>
    </ScalarVariable>
    <!-- 628 -->
    <ScalarVariable name="der(state.span[4].T_elastic)" valueReference="628" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].T_elastic">
      <Real unit="N/s" derivative="219"/>
    </ScalarVariable>
    <!-- 629 -->
    <ScalarVariable name="der(state.span[1].w[1])" valueReference="629" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[1]">
      <Real unit="m/s" derivative="220"/>
    </ScalarVariable>
    <!-- 630 -->
    <ScalarVariable name="der(state.span[1].w[2])" valueReference="630" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[2]">
      <Real unit="m/s" derivative="221"/>
    </ScalarVariable>
    <!-- 631 -->
    <ScalarVariable name="der(state.span[1].w[3])" valueReference="631" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[3]">
      <Real unit="m/s" derivative="222"/>
    </ScalarVariable>
    <!-- 632 -->
    <ScalarVariable name="der(state.span[1].w[4])" valueReference="632" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[4]">
      <Real unit="m/s" derivative="223"/>
    </ScalarVariable>
    <!-- 633 -->
    <ScalarVariable name="der(state.span[1].w[5])" valueReference="633" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[5]">
      <Real unit="m/s" derivative="224"/>
    </ScalarVariable>
    <!-- 634 -->
    <ScalarVariable name="der(state.span[1].w[6])" valueReference="634" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[6]">
      <Real unit="m/s" derivative="225"/>
    </ScalarVariable>
    <!-- 635 -->
    <ScalarVariable name="der(state.span[1].w[7])" valueReference="635" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[7]">
      <Real unit="m/s" derivative="226"/>
    </ScalarVariable>
    <!-- 636 -->
    <ScalarVariable name="der(state.span[1].w[8])" valueReference="636" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[8]">
      <Real unit="m/s" derivative="227"/>
    </ScalarVariable>
    <!-- 637 -->
    <ScalarVariable name="der(state.span[1].w[9])" valueReference="637" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[9]">
      <Real unit="m/s" derivative="228"/>
    </ScalarVariable>
    <!-- 638 -->
    <ScalarVariable name="der(state.span[1].w[10])" valueReference="638" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[10]">
      <Real unit="m/s" derivative="229"/>
    </ScalarVariable>
    <!-- 639 -->
    <ScalarVariable name="der(state.span[1].w[11])" valueReference="639" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[11]">
      <Real unit="m/s" derivative="230"/>
    </ScalarVariable>
    <!-- 640 -->
    <ScalarVariable name="der(state.span[1].w[12])" valueReference="640" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[12]">
      <Real unit="m/s" derivative="231"/>
    </ScalarVariable>
    <!-- 641 -->
    <ScalarVariable name="der(state.span[1].w[13])" valueReference="641" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[13]">
      <Real unit="m/s" derivative="232"/>
    </ScalarVariable>
    <!-- 642 -->
    <ScalarVariable name="der(state.span[1].w[14])" valueReference="642" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[14]">
      <Real unit="m/s" derivative="233"/>
    </ScalarVariable>
    <!-- 643 -->
    <ScalarVariable name="der(state.span[1].w[15])" valueReference="643" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[15]">
      <Real unit="m/s" derivative="234"/>
    </ScalarVariable>
    <!-- 644 -->
    <ScalarVariable name="der(state.span[1].w[16])" valueReference="644" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[16]">
      <Real unit="m/s" derivative="235"/>
    </ScalarVariable>
    <!-- 645 -->
    <ScalarVariable name="der(state.span[1].w[17])" valueReference="645" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[17]">
      <Real unit="m/s" derivative="236"/>
    </ScalarVariable>
    <!-- 646 -->
    <ScalarVariable name="der(state.span[1].w[18])" valueReference="646" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[18]">
      <Real unit="m/s" derivative="237"/>
    </ScalarVariable>
    <!-- 647 -->
    <ScalarVariable name="der(state.span[1].w[19])" valueReference="647" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[19]">
      <Real unit="m/s" derivative="238"/>
    </ScalarVariable>
    <!-- 648 -->
    <ScalarVariable name="der(state.span[1].w[20])" valueReference="648" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[20]">
      <Real unit="m/s" derivative="239"/>
    </ScalarVariable>
    <!-- 649 -->
    <ScalarVariable name="der(state.span[1].w[21])" valueReference="649" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[21]">
      <Real unit="m/s" derivative="240"/>
    </ScalarVariable>
    <!-- 650 -->
    <ScalarVariable name="der(state.span[1].w[22])" valueReference="650" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[22]">
      <Real unit="m/s" derivative="241"/>
    </ScalarVariable>
    <!-- 651 -->
    <ScalarVariable name="der(state.span[1].w[23])" valueReference="651" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[23]">
      <Real unit="m/s" derivative="242"/>
    </ScalarVariable>
    <!-- 652 -->
    <ScalarVariable name="der(state.span[1].w[24])" valueReference="652" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[24]">
      <Real unit="m/s" derivative="243"/>
    </ScalarVariable>
    <!-- 653 -->
    <ScalarVariable name="der(state.span[1].w[25])" valueReference="653" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[25]">
      <Real unit="m/s" derivative="244"/>
    </ScalarVariable>
    <!-- 654 -->
    <ScalarVariable name="der(state.span[1].w[26])" valueReference="654" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[26]">
      <Real unit="m/s" derivative="245"/>
    </ScalarVariable>
    <!-- 655 -->
    <ScalarVariable name="der(state.span[1].w[27])" valueReference="655" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[27]">
      <Real unit="m/s" derivative="246"/>
    </ScalarVariable>
    <!-- 656 -->
    <ScalarVariable name="der(state.span[1].w[28])" valueReference="656" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[28]">
      <Real unit="m/s" derivative="247"/>
    </ScalarVariable>
    <!-- 657 -->
    <ScalarVariable name="der(state.span[1].w[29])" valueReference="657" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[29]">
      <Real unit="m/s" derivative="248"/>
    </ScalarVariable>
    <!-- 658 -->
    <ScalarVariable name="der(state.span[1].w[30])" valueReference="658" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[30]">
      <Real unit="m/s" derivative="249"/>
    </ScalarVariable>
    <!-- 659 -->
    <ScalarVariable name="der(state.span[1].w[31])" valueReference="659" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[31]">
      <Real unit="m/s" derivative="250"/>
    </ScalarVariable>
    <!-- 660 -->
    <ScalarVariable name="der(state.span[1].w[32])" valueReference="660" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[32]">
      <Real unit="m/s" derivative="251"/>
    </ScalarVariable>
    <!-- 661 -->
    <ScalarVariable name="der(state.span[1].w[33])" valueReference="661" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[33]">
      <Real unit="m/s" derivative="252"/>
    </ScalarVariable>
    <!-- 662 -->
    <ScalarVariable name="der(state.span[1].w[34])" valueReference="662" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[34]">
      <Real unit="m/s" derivative="253"/>
    </ScalarVariable>
    <!-- 663 -->
    <ScalarVariable name="der(state.span[1].w[35])" valueReference="663" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[35]">
      <Real unit="m/s" derivative="254"/>
    </ScalarVariable>
    <!-- 664 -->
    <ScalarVariable name="der(state.span[1].w[36])" valueReference="664" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[36]">
      <Real unit="m/s" derivative="255"/>
    </ScalarVariable>
    <!-- 665 -->
    <ScalarVariable name="der(state.span[1].w[37])" valueReference="665" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[37]">
      <Real unit="m/s" derivative="256"/>
    </ScalarVariable>
    <!-- 666 -->
    <ScalarVariable name="der(state.span[1].w[38])" valueReference="666" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[38]">
      <Real unit="m/s" derivative="257"/>
    </ScalarVariable>
    <!-- 667 -->
    <ScalarVariable name="der(state.span[1].w[39])" valueReference="667" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[39]">
      <Real unit="m/s" derivative="258"/>
    </ScalarVariable>
    <!-- 668 -->
    <ScalarVariable name="der(state.span[1].w[40])" valueReference="668" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[40]">
      <Real unit="m/s" derivative="259"/>
    </ScalarVariable>
    <!-- 669 -->
    <ScalarVariable name="der(state.span[1].w[41])" valueReference="669" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[41]">
      <Real unit="m/s" derivative="260"/>
    </ScalarVariable>
    <!-- 670 -->
    <ScalarVariable name="der(state.span[1].w[42])" valueReference="670" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[42]">
      <Real unit="m/s" derivative="261"/>
    </ScalarVariable>
    <!-- 671 -->
    <ScalarVariable name="der(state.span[1].w[43])" valueReference="671" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[43]">
      <Real unit="m/s" derivative="262"/>
    </ScalarVariable>
    <!-- 672 -->
    <ScalarVariable name="der(state.span[1].w[44])" valueReference="672" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[44]">
      <Real unit="m/s" derivative="263"/>
    </ScalarVariable>
    <!-- 673 -->
    <ScalarVariable name="der(state.span[1].w[45])" valueReference="673" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[45]">
      <Real unit="m/s" derivative="264"/>
    </ScalarVariable>
    <!-- 674 -->
    <ScalarVariable name="der(state.span[1].w[46])" valueReference="674" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[46]">
      <Real unit="m/s" derivative="265"/>
    </ScalarVariable>
    <!-- 675 -->
    <ScalarVariable name="der(state.span[1].w[47])" valueReference="675" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[47]">
      <Real unit="m/s" derivative="266"/>
    </ScalarVariable>
    <!-- 676 -->
    <ScalarVariable name="der(state.span[1].w[48])" valueReference="676" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[48]">
      <Real unit="m/s" derivative="267"/>
    </ScalarVariable>
    <!-- 677 -->
    <ScalarVariable name="der(state.span[1].w[49])" valueReference="677" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[49]">
      <Real unit="m/s" derivative="268"/>
    </ScalarVariable>
    <!-- 678 -->
    <ScalarVariable name="der(state.span[1].wdot[1])" valueReference="678" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[1]">
      <Real unit="m/s2" derivative="269"/>
    </ScalarVariable>
    <!-- 679 -->
    <ScalarVariable name="der(state.span[1].wdot[2])" valueReference="679" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[2]">
      <Real unit="m/s2" derivative="270"/>
    </ScalarVariable>
    <!-- 680 -->
    <ScalarVariable name="der(state.span[1].wdot[3])" valueReference="680" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[3]">
      <Real unit="m/s2" derivative="271"/>
    </ScalarVariable>
    <!-- 681 -->
    <ScalarVariable name="der(state.span[1].wdot[4])" valueReference="681" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[4]">
      <Real unit="m/s2" derivative="272"/>
    </ScalarVariable>
    <!-- 682 -->
    <ScalarVariable name="der(state.span[1].wdot[5])" valueReference="682" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[5]">
      <Real unit="m/s2" derivative="273"/>
    </ScalarVariable>
    <!-- 683 -->
    <ScalarVariable name="der(state.span[1].wdot[6])" valueReference="683" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[6]">
      <Real unit="m/s2" derivative="274"/>
    </ScalarVariable>
    <!-- 684 -->
    <ScalarVariable name="der(state.span[1].wdot[7])" valueReference="684" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[7]">
      <Real unit="m/s2" derivative="275"/>
    </ScalarVariable>
    <!-- 685 -->
    <ScalarVariable name="der(state.span[1].wdot[8])" valueReference="685" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[8]">
      <Real unit="m/s2" derivative="276"/>
    </ScalarVariable>
    <!-- 686 -->
    <ScalarVariable name="der(state.span[1].wdot[9])" valueReference="686" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[9]">
      <Real unit="m/s2" derivative="277"/>
    </ScalarVariable>
    <!-- 687 -->
    <ScalarVariable name="der(state.span[1].wdot[10])" valueReference="687" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[10]">
      <Real unit="m/s2" derivative="278"/>
    </ScalarVariable>
    <!-- 688 -->
    <ScalarVariable name="der(state.span[1].wdot[11])" valueReference="688" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[11]">
      <Real unit="m/s2" derivative="279"/>
    </ScalarVariable>
    <!-- 689 -->
    <ScalarVariable name="der(state.span[1].wdot[12])" valueReference="689" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[12]">
      <Real unit="m/s2" derivative="280"/>
    </ScalarVariable>
    <!-- 690 -->
    <ScalarVariable name="der(state.span[1].wdot[13])" valueReference="690" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[13]">
      <Real unit="m/s2" derivative="281"/>
    </ScalarVariable>
    <!-- 691 -->
    <ScalarVariable name="der(state.span[1].wdot[14])" valueReference="691" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[14]">
      <Real unit="m/s2" derivative="282"/>
    </ScalarVariable>
    <!-- 692 -->
    <ScalarVariable name="der(state.span[1].wdot[15])" valueReference="692" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[15]">
      <Real unit="m/s2" derivative="283"/>
    </ScalarVariable>
    <!-- 693 -->
    <ScalarVariable name="der(state.span[1].wdot[16])" valueReference="693" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[16]">
      <Real unit="m/s2" derivative="284"/>
    </ScalarVariable>
    <!-- 694 -->
    <ScalarVariable name="der(state.span[1].wdot[17])" valueReference="694" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[17]">
      <Real unit="m/s2" derivative="285"/>
    </ScalarVariable>
    <!-- 695 -->
    <ScalarVariable name="der(state.span[1].wdot[18])" valueReference="695" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[18]">
      <Real unit="m/s2" derivative="286"/>
    </ScalarVariable>
    <!-- 696 -->
    <ScalarVariable name="der(state.span[1].wdot[19])" valueReference="696" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[19]">
      <Real unit="m/s2" derivative="287"/>
    </ScalarVariable>
    <!-- 697 -->
    <ScalarVariable name="der(state.span[1].wdot[20])" valueReference="697" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[20]">
      <Real unit="m/s2" derivative="288"/>
    </ScalarVariable>
    <!-- 698 -->
    <ScalarVariable name="der(state.span[1].wdot[21])" valueReference="698" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[21]">
      <Real unit="m/s2" derivative="289"/>
    </ScalarVariable>
    <!-- 699 -->
    <ScalarVariable name="der(state.span[1].wdot[22])" valueReference="699" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[22]">
      <Real unit="m/s2" derivative="290"/>
    </ScalarVariable>
    <!-- 700 -->
    <ScalarVariable name="der(state.span[1].wdot[23])" valueReference="700" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[23]">
      <Real unit="m/s2" derivative="291"/>
    </ScalarVariable>
    <!-- 701 -->
    <ScalarVariable name="der(state.span[1].wdot[24])" valueReference="701" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[24]">
      <Real unit="m/s2" derivative="292"/>
    </ScalarVariable>
    <!-- 702 -->
    <ScalarVariable name="der(state.span[1].wdot[25])" valueReference="702" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[25]">
      <Real unit="m/s2" derivative="293"/>
    </ScalarVariable>
    <!-- 703 -->
    <ScalarVariable name="der(state.span[1].wdot[26])" valueReference="703" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[26]">
      <Real unit="m/s2" derivative="294"/>
    </ScalarVariable>
    <!-- 704 -->
    <ScalarVariable name="der(state.span[1].wdot[27])" valueReference="704" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[27]">
      <Real unit="m/s2" derivative="295"/>
    </ScalarVariable>
    <!-- 705 -->
    <ScalarVariable name="der(state.span[1].wdot[28])" valueReference="705" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[28]">
      <Real unit="m/s2" derivative="296"/>
    </ScalarVariable>
    <!-- 706 -->
    <ScalarVariable name="der(state.span[1].wdot[29])" valueReference="706" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[29]">
      <Real unit="m/s2" derivative="297"/>
    </ScalarVariable>
    <!-- 707 -->
    <ScalarVariable name="der(state.span[1].wdot[30])" valueReference="707" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[30]">
      <Real unit="m/s2" derivative="298"/>
    </ScalarVariable>
    <!-- 708 -->
    <ScalarVariable name="der(state.span[1].wdot[31])" valueReference="708" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[31]">
      <Real unit="m/s2" derivative="299"/>
    </ScalarVariable>
    <!-- 709 -->
    <ScalarVariable name="der(state.span[1].wdot[32])" valueReference="709" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[32]">
      <Real unit="m/s2" derivative="300"/>
    </ScalarVariable>
    <!-- 710 -->
    <ScalarVariable name="der(state.span[1].wdot[33])" valueReference="710" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[33]">
      <Real unit="m/s2" derivative="301"/>
    </ScalarVariable>
    <!-- 711 -->
    <ScalarVariable name="der(state.span[1].wdot[34])" valueReference="711" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[34]">
      <Real unit="m/s2" derivative="302"/>
    </ScalarVariable>
    <!-- 712 -->
    <ScalarVariable name="der(state.span[1].wdot[35])" valueReference="712" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[35]">
      <Real unit="m/s2" derivative="303"/>
    </ScalarVariable>
    <!-- 713 -->
    <ScalarVariable name="der(state.span[1].wdot[36])" valueReference="713" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[36]">
      <Real unit="m/s2" derivative="304"/>
    </ScalarVariable>
    <!-- 714 -->
    <ScalarVariable name="der(state.span[1].wdot[37])" valueReference="714" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[37]">
      <Real unit="m/s2" derivative="305"/>
    </ScalarVariable>
    <!-- 715 -->
    <ScalarVariable name="der(state.span[1].wdot[38])" valueReference="715" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[38]">
      <Real unit="m/s2" derivative="306"/>
    </ScalarVariable>
    <!-- 716 -->
    <ScalarVariable name="der(state.span[1].wdot[39])" valueReference="716" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[39]">
      <Real unit="m/s2" derivative="307"/>
    </ScalarVariable>
    <!-- 717 -->
    <ScalarVariable name="der(state.span[1].wdot[40])" valueReference="717" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[40]">
      <Real unit="m/s2" derivative="308"/>
    </ScalarVariable>
    <!-- 718 -->
    <ScalarVariable name="der(state.span[1].wdot[41])" valueReference="718" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[41]">
      <Real unit="m/s2" derivative="309"/>
    </ScalarVariable>
    <!-- 719 -->
    <ScalarVariable name="der(state.span[1].wdot[42])" valueReference="719" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[42]">
      <Real unit="m/s2" derivative="310"/>
    </ScalarVariable>
    <!-- 720 -->
    <ScalarVariable name="der(state.span[1].wdot[43])" valueReference="720" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[43]">
      <Real unit="m/s2" derivative="311"/>
    </ScalarVariable>
    <!-- 721 -->
    <ScalarVariable name="der(state.span[1].wdot[44])" valueReference="721" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[44]">
      <Real unit="m/s2" derivative="312"/>
    </ScalarVariable>
    <!-- 722 -->
    <ScalarVariable name="der(state.span[1].wdot[45])" valueReference="722" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[45]">
      <Real unit="m/s2" derivative="313"/>
    </ScalarVariable>
    <!-- 723 -->
    <ScalarVariable name="der(state.span[1].wdot[46])" valueReference="723" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[46]">
      <Real unit="m/s2" derivative="314"/>
    </ScalarVariable>
    <!-- 724 -->
    <ScalarVariable name="der(state.span[1].wdot[47])" valueReference="724" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[47]">
      <Real unit="m/s2" derivative="315"/>
    </ScalarVariable>
    <!-- 725 -->
    <ScalarVariable name="der(state.span[1].wdot[48])" valueReference="725" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[48]">
      <Real unit="m/s2" derivative="316"/>
    </ScalarVariable>
    <!-- 726 -->
    <ScalarVariable name="der(state.span[1].wdot[49])" valueReference="726" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[49]">
      <Real unit="m/s2" derivative="317"/>
    </ScalarVariable>
    <!-- 727 -->
    <ScalarVariable name="der(state.span[2].w[1])" valueReference="727" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[1]">
      <Real unit="m/s" derivative="318"/>
    </ScalarVariable>
    <!-- 728 -->
    <ScalarVariable name="der(state.span[2].w[2])" valueReference="728" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[2]">
      <Real unit="m/s" derivative="319"/>
    </ScalarVariable>
    <!-- 729 -->
    <ScalarVariable name="der(state.span[2].w[3])" valueReference="729" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[3]">
      <Real unit="m/s" derivative="320"/>
    </ScalarVariable>
    <!-- 730 -->
    <ScalarVariable name="der(state.span[2].w[4])" valueReference="730" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[4]">
      <Real unit="m/s" derivative="321"/>
    </ScalarVariable>
    <!-- 731 -->
    <ScalarVariable name="der(state.span[2].w[5])" valueReference="731" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[5]">
      <Real unit="m/s" derivative="322"/>
    </ScalarVariable>
    <!-- 732 -->
    <ScalarVariable name="der(state.span[2].w[6])" valueReference="732" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[6]">
      <Real unit="m/s" derivative="323"/>
    </ScalarVariable>
    <!-- 733 -->
    <ScalarVariable name="der(state.span[2].w[7])" valueReference="733" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[7]">
      <Real unit="m/s" derivative="324"/>
    </ScalarVariable>
    <!-- 734 -->
    <ScalarVariable name="der(state.span[2].w[8])" valueReference="734" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[8]">
      <Real unit="m/s" derivative="325"/>
    </ScalarVariable>
    <!-- 735 -->
    <ScalarVariable name="der(state.span[2].w[9])" valueReference="735" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[9]">
      <Real unit="m/s" derivative="326"/>
    </ScalarVariable>
    <!-- 736 -->
    <ScalarVariable name="der(state.span[2].w[10])" valueReference="736" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[10]">
      <Real unit="m/s" derivative="327"/>
    </ScalarVariable>
    <!-- 737 -->
    <ScalarVariable name="der(state.span[2].w[11])" valueReference="737" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[11]">
      <Real unit="m/s" derivative="328"/>
    </ScalarVariable>
    <!-- 738 -->
    <ScalarVariable name="der(state.span[2].w[12])" valueReference="738" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[12]">
      <Real unit="m/s" derivative="329"/>
    </ScalarVariable>
    <!-- 739 -->
    <ScalarVariable name="der(state.span[2].w[13])" valueReference="739" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[13]">
      <Real unit="m/s" derivative="330"/>
    </ScalarVariable>
    <!-- 740 -->
    <ScalarVariable name="der(state.span[2].w[14])" valueReference="740" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[14]">
      <Real unit="m/s" derivative="331"/>
    </ScalarVariable>
    <!-- 741 -->
    <ScalarVariable name="der(state.span[2].w[15])" valueReference="741" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[15]">
      <Real unit="m/s" derivative="332"/>
    </ScalarVariable>
    <!-- 742 -->
    <ScalarVariable name="der(state.span[2].w[16])" valueReference="742" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[16]">
      <Real unit="m/s" derivative="333"/>
    </ScalarVariable>
    <!-- 743 -->
    <ScalarVariable name="der(state.span[2].w[17])" valueReference="743" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[17]">
      <Real unit="m/s" derivative="334"/>
    </ScalarVariable>
    <!-- 744 -->
    <ScalarVariable name="der(state.span[2].w[18])" valueReference="744" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[18]">
      <Real unit="m/s" derivative="335"/>
    </ScalarVariable>
    <!-- 745 -->
    <ScalarVariable name="der(state.span[2].w[19])" valueReference="745" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[19]">
      <Real unit="m/s" derivative="336"/>
    </ScalarVariable>
    <!-- 746 -->
    <ScalarVariable name="der(state.span[2].w[20])" valueReference="746" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[20]">
      <Real unit="m/s" derivative="337"/>
    </ScalarVariable>
    <!-- 747 -->
    <ScalarVariable name="der(state.span[2].w[21])" valueReference="747" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[21]">
      <Real unit="m/s" derivative="338"/>
    </ScalarVariable>
    <!-- 748 -->
    <ScalarVariable name="der(state.span[2].w[22])" valueReference="748" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[22]">
      <Real unit="m/s" derivative="339"/>
    </ScalarVariable>
    <!-- 749 -->
    <ScalarVariable name="der(state.span[2].w[23])" valueReference="749" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[23]">
      <Real unit="m/s" derivative="340"/>
    </ScalarVariable>
    <!-- 750 -->
    <ScalarVariable name="der(state.span[2].w[24])" valueReference="750" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[24]">
      <Real unit="m/s" derivative="341"/>
    </ScalarVariable>
    <!-- 751 -->
    <ScalarVariable name="der(state.span[2].w[25])" valueReference="751" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[25]">
      <Real unit="m/s" derivative="342"/>
    </ScalarVariable>
    <!-- 752 -->
    <ScalarVariable name="der(state.span[2].w[26])" valueReference="752" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[26]">
      <Real unit="m/s" derivative="343"/>
    </ScalarVariable>
    <!-- 753 -->
    <ScalarVariable name="der(state.span[2].w[27])" valueReference="753" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[27]">
      <Real unit="m/s" derivative="344"/>
    </ScalarVariable>
    <!-- 754 -->
    <ScalarVariable name="der(state.span[2].w[28])" valueReference="754" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[28]">
      <Real unit="m/s" derivative="345"/>
    </ScalarVariable>
    <!-- 755 -->
    <ScalarVariable name="der(state.span[2].w[29])" valueReference="755" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[29]">
      <Real unit="m/s" derivative="346"/>
    </ScalarVariable>
    <!-- 756 -->
    <ScalarVariable name="der(state.span[2].w[30])" valueReference="756" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[30]">
      <Real unit="m/s" derivative="347"/>
    </ScalarVariable>
    <!-- 757 -->
    <ScalarVariable name="der(state.span[2].w[31])" valueReference="757" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[31]">
      <Real unit="m/s" derivative="348"/>
    </ScalarVariable>
    <!-- 758 -->
    <ScalarVariable name="der(state.span[2].w[32])" valueReference="758" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[32]">
      <Real unit="m/s" derivative="349"/>
    </ScalarVariable>
    <!-- 759 -->
    <ScalarVariable name="der(state.span[2].w[33])" valueReference="759" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[33]">
      <Real unit="m/s" derivative="350"/>
    </ScalarVariable>
    <!-- 760 -->
    <ScalarVariable name="der(state.span[2].w[34])" valueReference="760" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[34]">
      <Real unit="m/s" derivative="351"/>
    </ScalarVariable>
    <!-- 761 -->
    <ScalarVariable name="der(state.span[2].w[35])" valueReference="761" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[35]">
      <Real unit="m/s" derivative="352"/>
    </ScalarVariable>
    <!-- 762 -->
    <ScalarVariable name="der(state.span[2].w[36])" valueReference="762" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[36]">
      <Real unit="m/s" derivative="353"/>
    </ScalarVariable>
    <!-- 763 -->
    <ScalarVariable name="der(state.span[2].w[37])" valueReference="763" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[37]">
      <Real unit="m/s" derivative="354"/>
    </ScalarVariable>
    <!-- 764 -->
    <ScalarVariable name="der(state.span[2].w[38])" valueReference="764" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[38]">
      <Real unit="m/s" derivative="355"/>
    </ScalarVariable>
    <!-- 765 -->
    <ScalarVariable name="der(state.span[2].w[39])" valueReference="765" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[39]">
      <Real unit="m/s" derivative="356"/>
    </ScalarVariable>
    <!-- 766 -->
    <ScalarVariable name="der(state.span[2].w[40])" valueReference="766" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[40]">
      <Real unit="m/s" derivative="357"/>
    </ScalarVariable>
    <!-- 767 -->
    <ScalarVariable name="der(state.span[2].w[41])" valueReference="767" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[41]">
      <Real unit="m/s" derivative="358"/>
    </ScalarVariable>
    <!-- 768 -->
    <ScalarVariable name="der(state.span[2].w[42])" valueReference="768" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[42]">
      <Real unit="m/s" derivative="359"/>
    </ScalarVariable>
    <!-- 769 -->
    <ScalarVariable name="der(state.span[2].w[43])" valueReference="769" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[43]">
      <Real unit="m/s" derivative="360"/>
    </ScalarVariable>
    <!-- 770 -->
    <ScalarVariable name="der(state.span[2].w[44])" valueReference="770" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[44]">
      <Real unit="m/s" derivative="361"/>
    </ScalarVariable>
    <!-- 771 -->
    <ScalarVariable name="der(state.span[2].w[45])" valueReference="771" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[45]">
      <Real unit="m/s" derivative="362"/>
    </ScalarVariable>
    <!-- 772 -->
    <ScalarVariable name="der(state.span[2].w[46])" valueReference="772" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[46]">
      <Real unit="m/s" derivative="363"/>
    </ScalarVariable>
    <!-- 773 -->
    <ScalarVariable name="der(state.span[2].w[47])" valueReference="773" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[47]">
      <Real unit="m/s" derivative="364"/>
    </ScalarVariable>
    <!-- 774 -->
    <ScalarVariable name="der(state.span[2].w[48])" valueReference="774" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[48]">
      <Real unit="m/s" derivative="365"/>
    </ScalarVariable>
    <!-- 775 -->
    <ScalarVariable name="der(state.span[2].w[49])" valueReference="775" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[49]">
      <Real unit="m/s" derivative="366"/>
    </ScalarVariable>
    <!-- 776 -->
    <ScalarVariable name="der(state.span[2].wdot[1])" valueReference="776" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[1]">
      <Real unit="m/s2" derivative="367"/>
    </ScalarVariable>
    <!-- 777 -->
    <ScalarVariable name="der(state.span[2].wdot[2])" valueReference="777" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[2]">
      <Real unit="m/s2" derivative="368"/>
    </ScalarVariable>
    <!-- 778 -->
    <ScalarVariable name="der(state.span[2].wdot[3])" valueReference="778" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[3]">
      <Real unit="m/s2" derivative="369"/>
    </ScalarVariable>
    <!-- 779 -->
    <ScalarVariable name="der(state.span[2].wdot[4])" valueReference="779" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[4]">
      <Real unit="m/s2" derivative="370"/>
    </ScalarVariable>
    <!-- 780 -->
    <ScalarVariable name="der(state.span[2].wdot[5])" valueReference="780" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[5]">
      <Real unit="m/s2" derivative="371"/>
    </ScalarVariable>
    <!-- 781 -->
    <ScalarVariable name="der(state.span[2].wdot[6])" valueReference="781" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[6]">
      <Real unit="m/s2" derivative="372"/>
    </ScalarVariable>
    <!-- 782 -->
    <ScalarVariable name="der(state.span[2].wdot[7])" valueReference="782" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[7]">
      <Real unit="m/s2" derivative="373"/>
    </ScalarVariable>
    <!-- 783 -->
    <ScalarVariable name="der(state.span[2].wdot[8])" valueReference="783" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[8]">
      <Real unit="m/s2" derivative="374"/>
    </ScalarVariable>
    <!-- 784 -->
    <ScalarVariable name="der(state.span[2].wdot[9])" valueReference="784" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[9]">
      <Real unit="m/s2" derivative="375"/>
    </ScalarVariable>
    <!-- 785 -->
    <ScalarVariable name="der(state.span[2].wdot[10])" valueReference="785" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[10]">
      <Real unit="m/s2" derivative="376"/>
    </ScalarVariable>
    <!-- 786 -->
    <ScalarVariable name="der(state.span[2].wdot[11])" valueReference="786" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[11]">
      <Real unit="m/s2" derivative="377"/>
    </ScalarVariable>
    <!-- 787 -->
    <ScalarVariable name="der(state.span[2].wdot[12])" valueReference="787" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[12]">
      <Real unit="m/s2" derivative="378"/>
    </ScalarVariable>
    <!-- 788 -->
    <ScalarVariable name="der(state.span[2].wdot[13])" valueReference="788" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[13]">
      <Real unit="m/s2" derivative="379"/>
    </ScalarVariable>
    <!-- 789 -->
    <ScalarVariable name="der(state.span[2].wdot[14])" valueReference="789" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[14]">
      <Real unit="m/s2" derivative="380"/>
    </ScalarVariable>
    <!-- 790 -->
    <ScalarVariable name="der(state.span[2].wdot[15])" valueReference="790" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[15]">
      <Real unit="m/s2" derivative="381"/>
    </ScalarVariable>
    <!-- 791 -->
    <ScalarVariable name="der(state.span[2].wdot[16])" valueReference="791" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[16]">
      <Real unit="m/s2" derivative="382"/>
    </ScalarVariable>
    <!-- 792 -->
    <ScalarVariable name="der(state.span[2].wdot[17])" valueReference="792" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[17]">
      <Real unit="m/s2" derivative="383"/>
    </ScalarVariable>
    <!-- 793 -->
    <ScalarVariable name="der(state.span[2].wdot[18])" valueReference="793" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[18]">
      <Real unit="m/s2" derivative="384"/>
    </ScalarVariable>
    <!-- 794 -->
    <ScalarVariable name="der(state.span[2].wdot[19])" valueReference="794" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[19]">
      <Real unit="m/s2" derivative="385"/>
    </ScalarVariable>
    <!-- 795 -->
    <ScalarVariable name="der(state.span[2].wdot[20])" valueReference="795" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[20]">
      <Real unit="m/s2" derivative="386"/>
    </ScalarVariable>
    <!-- 796 -->
    <ScalarVariable name="der(state.span[2].wdot[21])" valueReference="796" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[21]">
      <Real unit="m/s2" derivative="387"/>
    </ScalarVariable>
    <!-- 797 -->
    <ScalarVariable name="der(state.span[2].wdot[22])" valueReference="797" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[22]">
      <Real unit="m/s2" derivative="388"/>
    </ScalarVariable>
    <!-- 798 -->
    <ScalarVariable name="der(state.span[2].wdot[23])" valueReference="798" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[23]">
      <Real unit="m/s2" derivative="389"/>
    </ScalarVariable>
    <!-- 799 -->
    <ScalarVariable name="der(state.span[2].wdot[24])" valueReference="799" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[24]">
      <Real unit="m/s2" derivative="390"/>
    </ScalarVariable>
    <!-- 800 -->
    <ScalarVariable name="der(state.span[2].wdot[25])" valueReference="800" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[25]">
      <Real unit="m/s2" derivative="391"/>
    </ScalarVariable>
    <!-- 801 -->
    <ScalarVariable name="der(state.span[2].wdot[26])" valueReference="801" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[26]">
      <Real unit="m/s2" derivative="392"/>
    </ScalarVariable>
    <!-- 802 -->
    <ScalarVariable name="der(state.span[2].wdot[27])" valueReference="802" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[27]">
      <Real unit="m/s2" derivative="393"/>
    </ScalarVariable>
    <!-- 803 -->
    <ScalarVariable name="der(state.span[2].wdot[28])" valueReference="803" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[28]">
      <Real unit="m/s2" derivative="394"/>
    </ScalarVariable>
    <!-- 804 -->
    <ScalarVariable name="der(state.span[2].wdot[29])" valueReference="804" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[29]">
      <Real unit="m/s2" derivative="395"/>
    </ScalarVariable>
    <!-- 805 -->
    <ScalarVariable name="der(state.span[2].wdot[30])" valueReference="805" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[30]">
      <Real unit="m/s2" derivative="396"/>
    </ScalarVariable>
    <!-- 806 -->
    <ScalarVariable name="der(state.span[2].wdot[31])" valueReference="806" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[31]">
      <Real unit="m/s2" derivative="397"/>
    </ScalarVariable>
    <!-- 807 -->
    <ScalarVariable name="der(state.span[2].wdot[32])" valueReference="807" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[32]">
      <Real unit="m/s2" derivative="398"/>
    </ScalarVariable>
    <!-- 808 -->
    <ScalarVariable name="der(state.span[2].wdot[33])" valueReference="808" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[33]">
      <Real unit="m/s2" derivative="399"/>
    </ScalarVariable>
    <!-- 809 -->
    <ScalarVariable name="der(state.span[2].wdot[34])" valueReference="809" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[34]">
      <Real unit="m/s2" derivative="400"/>
    </ScalarVariable>
    <!-- 810 -->
    <ScalarVariable name="der(state.span[2].wdot[35])" valueReference="810" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[35]">
      <Real unit="m/s2" derivative="401"/>
    </ScalarVariable>
    <!-- 811 -->
    <ScalarVariable name="der(state.span[2].wdot[36])" valueReference="811" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[36]">
      <Real unit="m/s2" derivative="402"/>
    </ScalarVariable>
    <!-- 812 -->
    <ScalarVariable name="der(state.span[2].wdot[37])" valueReference="812" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[37]">
      <Real unit="m/s2" derivative="403"/>
    </ScalarVariable>
    <!-- 813 -->
    <ScalarVariable name="der(state.span[2].wdot[38])" valueReference="813" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[38]">
      <Real unit="m/s2" derivative="404"/>
    </ScalarVariable>
    <!-- 814 -->
    <ScalarVariable name="der(state.span[2].wdot[39])" valueReference="814" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[39]">
      <Real unit="m/s2" derivative="405"/>
    </ScalarVariable>
    <!-- 815 -->
    <ScalarVariable name="der(state.span[2].wdot[40])" valueReference="815" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[40]">
      <Real unit="m/s2" derivative="406"/>
    </ScalarVariable>
    <!-- 816 -->
    <ScalarVariable name="der(state.span[2].wdot[41])" valueReference="816" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[41]">
      <Real unit="m/s2" derivative="407"/>
    </ScalarVariable>
    <!-- 817 -->
    <ScalarVariable name="der(state.span[2].wdot[42])" valueReference="817" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[42]">
      <Real unit="m/s2" derivative="408"/>
    </ScalarVariable>
    <!-- 818 -->
    <ScalarVariable name="der(state.span[2].wdot[43])" valueReference="818" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[43]">
      <Real unit="m/s2" derivative="409"/>
    </ScalarVariable>
    <!-- 819 -->
    <ScalarVariable name="der(state.span[2].wdot[44])" valueReference="819" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[44]">
      <Real unit="m/s2" derivative="410"/>
    </ScalarVariable>
    <!-- 820 -->
    <ScalarVariable name="der(state.span[2].wdot[45])" valueReference="820" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[45]">
      <Real unit="m/s2" derivative="411"/>
    </ScalarVariable>
    <!-- 821 -->
    <ScalarVariable name="der(state.span[2].wdot[46])" valueReference="821" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[46]">
      <Real unit="m/s2" derivative="412"/>
    </ScalarVariable>
    <!-- 822 -->
    <ScalarVariable name="der(state.span[2].wdot[47])" valueReference="822" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[47]">
      <Real unit="m/s2" derivative="413"/>
    </ScalarVariable>
    <!-- 823 -->
    <ScalarVariable name="der(state.span[2].wdot[48])" valueReference="823" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[48]">
      <Real unit="m/s2" derivative="414"/>
    </ScalarVariable>
    <!-- 824 -->
    <ScalarVariable name="der(state.span[2].wdot[49])" valueReference="824" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[49]">
      <Real unit="m/s2" derivative="415"/>
    </ScalarVariable>
    <!-- 825 -->
    <ScalarVariable name="der(state.span[3].w[1])" valueReference="825" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[1]">
      <Real unit="m/s" derivative="416"/>
    </ScalarVariable>
    <!-- 826 -->
    <ScalarVariable name="der(state.span[3].w[2])" valueReference="826" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[2]">
      <Real unit="m/s" derivative="417"/>
    </ScalarVariable>
    <!-- 827 -->
    <ScalarVariable name="der(state.span[3].w[3])" valueReference="827" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[3]">
      <Real unit="m/s" derivative="418"/>
    </ScalarVariable>
    <!-- 828 -->
    <ScalarVariable name="der(state.span[3].w[4])" valueReference="828" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[4]">
      <Real unit="m/s" derivative="419"/>
    </ScalarVariable>
    <!-- 829 -->
    <ScalarVariable name="der(state.span[3].w[5])" valueReference="829" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[5]">
      <Real unit="m/s" derivative="420"/>
    </ScalarVariable>
    <!-- 830 -->
    <ScalarVariable name="der(state.span[3].w[6])" valueReference="830" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[6]">
      <Real unit="m/s" derivative="421"/>
    </ScalarVariable>
    <!-- 831 -->
    <ScalarVariable name="der(state.span[3].w[7])" valueReference="831" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[7]">
      <Real unit="m/s" derivative="422"/>
    </ScalarVariable>
    <!-- 832 -->
    <ScalarVariable name="der(state.span[3].w[8])" valueReference="832" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[8]">
      <Real unit="m/s" derivative="423"/>
    </ScalarVariable>
    <!-- 833 -->
    <ScalarVariable name="der(state.span[3].w[9])" valueReference="833" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[9]">
      <Real unit="m/s" derivative="424"/>
    </ScalarVariable>
    <!-- 834 -->
    <ScalarVariable name="der(state.span[3].w[10])" valueReference="834" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[10]">
      <Real unit="m/s" derivative="425"/>
    </ScalarVariable>
    <!-- 835 -->
    <ScalarVariable name="der(state.span[3].w[11])" valueReference="835" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[11]">
      <Real unit="m/s" derivative="426"/>
    </ScalarVariable>
    <!-- 836 -->
    <ScalarVariable name="der(state.span[3].w[12])" valueReference="836" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[12]">
      <Real unit="m/s" derivative="427"/>
    </ScalarVariable>
    <!-- 837 -->
    <ScalarVariable name="der(state.span[3].w[13])" valueReference="837" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[13]">
      <Real unit="m/s" derivative="428"/>
    </ScalarVariable>
    <!-- 838 -->
    <ScalarVariable name="der(state.span[3].w[14])" valueReference="838" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[14]">
      <Real unit="m/s" derivative="429"/>
    </ScalarVariable>
    <!-- 839 -->
    <ScalarVariable name="der(state.span[3].w[15])" valueReference="839" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[15]">
      <Real unit="m/s" derivative="430"/>
    </ScalarVariable>
    <!-- 840 -->
    <ScalarVariable name="der(state.span[3].w[16])" valueReference="840" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[16]">
      <Real unit="m/s" derivative="431"/>
    </ScalarVariable>
    <!-- 841 -->
    <ScalarVariable name="der(state.span[3].w[17])" valueReference="841" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[17]">
      <Real unit="m/s" derivative="432"/>
    </ScalarVariable>
    <!-- 842 -->
    <ScalarVariable name="der(state.span[3].w[18])" valueReference="842" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[18]">
      <Real unit="m/s" derivative="433"/>
    </ScalarVariable>
    <!-- 843 -->
    <ScalarVariable name="der(state.span[3].w[19])" valueReference="843" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[19]">
      <Real unit="m/s" derivative="434"/>
    </ScalarVariable>
    <!-- 844 -->
    <ScalarVariable name="der(state.span[3].w[20])" valueReference="844" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[20]">
      <Real unit="m/s" derivative="435"/>
    </ScalarVariable>
    <!-- 845 -->
    <ScalarVariable name="der(state.span[3].w[21])" valueReference="845" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[21]">
      <Real unit="m/s" derivative="436"/>
    </ScalarVariable>
    <!-- 846 -->
    <ScalarVariable name="der(state.span[3].w[22])" valueReference="846" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[22]">
      <Real unit="m/s" derivative="437"/>
    </ScalarVariable>
    <!-- 847 -->
    <ScalarVariable name="der(state.span[3].w[23])" valueReference="847" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[23]">
      <Real unit="m/s" derivative="438"/>
    </ScalarVariable>
    <!-- 848 -->
    <ScalarVariable name="der(state.span[3].w[24])" valueReference="848" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[24]">
      <Real unit="m/s" derivative="439"/>
    </ScalarVariable>
    <!-- 849 -->
    <ScalarVariable name="der(state.span[3].w[25])" valueReference="849" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[25]">
      <Real unit="m/s" derivative="440"/>
    </ScalarVariable>
    <!-- 850 -->
    <ScalarVariable name="der(state.span[3].w[26])" valueReference="850" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[26]">
      <Real unit="m/s" derivative="441"/>
    </ScalarVariable>
    <!-- 851 -->
    <ScalarVariable name="der(state.span[3].w[27])" valueReference="851" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[27]">
      <Real unit="m/s" derivative="442"/>
    </ScalarVariable>
    <!-- 852 -->
    <ScalarVariable name="der(state.span[3].w[28])" valueReference="852" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[28]">
      <Real unit="m/s" derivative="443"/>
    </ScalarVariable>
    <!-- 853 -->
    <ScalarVariable name="der(state.span[3].w[29])" valueReference="853" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[29]">
      <Real unit="m/s" derivative="444"/>
    </ScalarVariable>
    <!-- 854 -->
    <ScalarVariable name="der(state.span[3].w[30])" valueReference="854" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[30]">
      <Real unit="m/s" derivative="445"/>
    </ScalarVariable>
    <!-- 855 -->
    <ScalarVariable name="der(state.span[3].w[31])" valueReference="855" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[31]">
      <Real unit="m/s" derivative="446"/>
    </ScalarVariable>
    <!-- 856 -->
    <ScalarVariable name="der(state.span[3].w[32])" valueReference="856" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[32]">
      <Real unit="m/s" derivative="447"/>
    </ScalarVariable>
    <!-- 857 -->
    <ScalarVariable name="der(state.span[3].w[33])" valueReference="857" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[33]">
      <Real unit="m/s" derivative="448"/>
    </ScalarVariable>
    <!-- 858 -->
    <ScalarVariable name="der(state.span[3].w[34])" valueReference="858" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[34]">
      <Real unit="m/s" derivative="449"/>
    </ScalarVariable>
    <!-- 859 -->
    <ScalarVariable name="der(state.span[3].w[35])" valueReference="859" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[35]">
      <Real unit="m/s" derivative="450"/>
    </ScalarVariable>
    <!-- 860 -->
    <ScalarVariable name="der(state.span[3].w[36])" valueReference="860" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[36]">
      <Real unit="m/s" derivative="451"/>
    </ScalarVariable>
    <!-- 861 -->
    <ScalarVariable name="der(state.span[3].w[37])" valueReference="861" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[37]">
      <Real unit="m/s" derivative="452"/>
    </ScalarVariable>
    <!-- 862 -->
    <ScalarVariable name="der(state.span[3].w[38])" valueReference="862" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[38]">
      <Real unit="m/s" derivative="453"/>
    </ScalarVariable>
    <!-- 863 -->
    <ScalarVariable name="der(state.span[3].w[39])" valueReference="863" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[39]">
      <Real unit="m/s" derivative="454"/>
    </ScalarVariable>
    <!-- 864 -->
    <ScalarVariable name="der(state.span[3].w[40])" valueReference="864" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[40]">
      <Real unit="m/s" derivative="455"/>
    </ScalarVariable>
    <!-- 865 -->
    <ScalarVariable name="der(state.span[3].w[41])" valueReference="865" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[41]">
      <Real unit="m/s" derivative="456"/>
    </ScalarVariable>
    <!-- 866 -->
    <ScalarVariable name="der(state.span[3].w[42])" valueReference="866" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[42]">
      <Real unit="m/s" derivative="457"/>
    </ScalarVariable>
    <!-- 867 -->
    <ScalarVariable name="der(state.span[3].w[43])" valueReference="867" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[43]">
      <Real unit="m/s" derivative="458"/>
    </ScalarVariable>
    <!-- 868 -->
    <ScalarVariable name="der(state.span[3].w[44])" valueReference="868" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[44]">
      <Real unit="m/s" derivative="459"/>
    </ScalarVariable>
    <!-- 869 -->
    <ScalarVariable name="der(state.span[3].w[45])" valueReference="869" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[45]">
      <Real unit="m/s" derivative="460"/>
    </ScalarVariable>
    <!-- 870 -->
    <ScalarVariable name="der(state.span[3].w[46])" valueReference="870" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[46]">
      <Real unit="m/s" derivative="461"/>
    </ScalarVariable>
    <!-- 871 -->
    <ScalarVariable name="der(state.span[3].w[47])" valueReference="871" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[47]">
      <Real unit="m/s" derivative="462"/>
    </ScalarVariable>
    <!-- 872 -->
    <ScalarVariable name="der(state.span[3].w[48])" valueReference="872" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[48]">
      <Real unit="m/s" derivative="463"/>
    </ScalarVariable>
    <!-- 873 -->
    <ScalarVariable name="der(state.span[3].w[49])" valueReference="873" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].w[49]">
      <Real unit="m/s" derivative="464"/>
    </ScalarVariable>
    <!-- 874 -->
    <ScalarVariable name="der(state.span[3].wdot[1])" valueReference="874" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[1]">
      <Real unit="m/s2" derivative="465"/>
    </ScalarVariable>
    <!-- 875 -->
    <ScalarVariable name="der(state.span[3].wdot[2])" valueReference="875" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[2]">
      <Real unit="m/s2" derivative="466"/>
    </ScalarVariable>
    <!-- 876 -->
    <ScalarVariable name="der(state.span[3].wdot[3])" valueReference="876" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[3]">
      <Real unit="m/s2" derivative="467"/>
    </ScalarVariable>
    <!-- 877 -->
    <ScalarVariable name="der(state.span[3].wdot[4])" valueReference="877" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[4]">
      <Real unit="m/s2" derivative="468"/>
    </ScalarVariable>
    <!-- 878 -->
    <ScalarVariable name="der(state.span[3].wdot[5])" valueReference="878" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[5]">
      <Real unit="m/s2" derivative="469"/>
    </ScalarVariable>
    <!-- 879 -->
    <ScalarVariable name="der(state.span[3].wdot[6])" valueReference="879" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[6]">
      <Real unit="m/s2" derivative="470"/>
    </ScalarVariable>
    <!-- 880 -->
    <ScalarVariable name="der(state.span[3].wdot[7])" valueReference="880" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[7]">
      <Real unit="m/s2" derivative="471"/>
    </ScalarVariable>
    <!-- 881 -->
    <ScalarVariable name="der(state.span[3].wdot[8])" valueReference="881" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[8]">
      <Real unit="m/s2" derivative="472"/>
    </ScalarVariable>
    <!-- 882 -->
    <ScalarVariable name="der(state.span[3].wdot[9])" valueReference="882" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[9]">
      <Real unit="m/s2" derivative="473"/>
    </ScalarVariable>
    <!-- 883 -->
    <ScalarVariable name="der(state.span[3].wdot[10])" valueReference="883" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[10]">
      <Real unit="m/s2" derivative="474"/>
    </ScalarVariable>
    <!-- 884 -->
    <ScalarVariable name="der(state.span[3].wdot[11])" valueReference="884" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[11]">
      <Real unit="m/s2" derivative="475"/>
    </ScalarVariable>
    <!-- 885 -->
    <ScalarVariable name="der(state.span[3].wdot[12])" valueReference="885" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[12]">
      <Real unit="m/s2" derivative="476"/>
    </ScalarVariable>
    <!-- 886 -->
    <ScalarVariable name="der(state.span[3].wdot[13])" valueReference="886" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[13]">
      <Real unit="m/s2" derivative="477"/>
    </ScalarVariable>
    <!-- 887 -->
    <ScalarVariable name="der(state.span[3].wdot[14])" valueReference="887" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[14]">
      <Real unit="m/s2" derivative="478"/>
    </ScalarVariable>
    <!-- 888 -->
    <ScalarVariable name="der(state.span[3].wdot[15])" valueReference="888" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[15]">
      <Real unit="m/s2" derivative="479"/>
    </ScalarVariable>
    <!-- 889 -->
    <ScalarVariable name="der(state.span[3].wdot[16])" valueReference="889" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[16]">
      <Real unit="m/s2" derivative="480"/>
    </ScalarVariable>
    <!-- 890 -->
    <ScalarVariable name="der(state.span[3].wdot[17])" valueReference="890" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[17]">
      <Real unit="m/s2" derivative="481"/>
    </ScalarVariable>
    <!-- 891 -->
    <ScalarVariable name="der(state.span[3].wdot[18])" valueReference="891" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[18]">
      <Real unit="m/s2" derivative="482"/>
    </ScalarVariable>
    <!-- 892 -->
    <ScalarVariable name="der(state.span[3].wdot[19])" valueReference="892" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[19]">
      <Real unit="m/s2" derivative="483"/>
    </ScalarVariable>
    <!-- 893 -->
    <ScalarVariable name="der(state.span[3].wdot[20])" valueReference="893" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[20]">
      <Real unit="m/s2" derivative="484"/>
    </ScalarVariable>
    <!-- 894 -->
    <ScalarVariable name="der(state.span[3].wdot[21])" valueReference="894" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[21]">
      <Real unit="m/s2" derivative="485"/>
    </ScalarVariable>
    <!-- 895 -->
    <ScalarVariable name="der(state.span[3].wdot[22])" valueReference="895" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[22]">
      <Real unit="m/s2" derivative="486"/>
    </ScalarVariable>
    <!-- 896 -->
    <ScalarVariable name="der(state.span[3].wdot[23])" valueReference="896" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[23]">
      <Real unit="m/s2" derivative="487"/>
    </ScalarVariable>
    <!-- 897 -->
    <ScalarVariable name="der(state.span[3].wdot[24])" valueReference="897" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[24]">
      <Real unit="m/s2" derivative="488"/>
    </ScalarVariable>
    <!-- 898 -->
    <ScalarVariable name="der(state.span[3].wdot[25])" valueReference="898" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[25]">
      <Real unit="m/s2" derivative="489"/>
    </ScalarVariable>
    <!-- 899 -->
    <ScalarVariable name="der(state.span[3].wdot[26])" valueReference="899" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[26]">
      <Real unit="m/s2" derivative="490"/>
    </ScalarVariable>
    <!-- 900 -->
    <ScalarVariable name="der(state.span[3].wdot[27])" valueReference="900" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[27]">
      <Real unit="m/s2" derivative="491"/>
    </ScalarVariable>
    <!-- 901 -->
    <ScalarVariable name="der(state.span[3].wdot[28])" valueReference="901" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[28]">
      <Real unit="m/s2" derivative="492"/>
    </ScalarVariable>
    <!-- 902 -->
    <ScalarVariable name="der(state.span[3].wdot[29])" valueReference="902" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[29]">
      <Real unit="m/s2" derivative="493"/>
    </ScalarVariable>
    <!-- 903 -->
    <ScalarVariable name="der(state.span[3].wdot[30])" valueReference="903" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[30]">
      <Real unit="m/s2" derivative="494"/>
    </ScalarVariable>
    <!-- 904 -->
    <ScalarVariable name="der(state.span[3].wdot[31])" valueReference="904" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[31]">
      <Real unit="m/s2" derivative="495"/>
    </ScalarVariable>
    <!-- 905 -->
    <ScalarVariable name="der(state.span[3].wdot[32])" valueReference="905" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[32]">
      <Real unit="m/s2" derivative="496"/>
    </ScalarVariable>
    <!-- 906 -->
    <ScalarVariable name="der(state.span[3].wdot[33])" valueReference="906" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[33]">
      <Real unit="m/s2" derivative="497"/>
    </ScalarVariable>
    <!-- 907 -->
    <ScalarVariable name="der(state.span[3].wdot[34])" valueReference="907" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[34]">
      <Real unit="m/s2" derivative="498"/>
    </ScalarVariable>
    <!-- 908 -->
    <ScalarVariable name="der(state.span[3].wdot[35])" valueReference="908" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[35]">
      <Real unit="m/s2" derivative="499"/>
    </ScalarVariable>
    <!-- 909 -->
    <ScalarVariable name="der(state.span[3].wdot[36])" valueReference="909" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[36]">
      <Real unit="m/s2" derivative="500"/>
    </ScalarVariable>
    <!-- 910 -->
    <ScalarVariable name="der(state.span[3].wdot[37])" valueReference="910" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[37]">
      <Real unit="m/s2" derivative="501"/>
    </ScalarVariable>
    <!-- 911 -->
    <ScalarVariable name="der(state.span[3].wdot[38])" valueReference="911" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[38]">
      <Real unit="m/s2" derivative="502"/>
    </ScalarVariable>
    <!-- 912 -->
    <ScalarVariable name="der(state.span[3].wdot[39])" valueReference="912" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[39]">
      <Real unit="m/s2" derivative="503"/>
    </ScalarVariable>
    <!-- 913 -->
    <ScalarVariable name="der(state.span[3].wdot[40])" valueReference="913" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[40]">
      <Real unit="m/s2" derivative="504"/>
    </ScalarVariable>
    <!-- 914 -->
    <ScalarVariable name="der(state.span[3].wdot[41])" valueReference="914" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[41]">
      <Real unit="m/s2" derivative="505"/>
    </ScalarVariable>
    <!-- 915 -->
    <ScalarVariable name="der(state.span[3].wdot[42])" valueReference="915" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[42]">
      <Real unit="m/s2" derivative="506"/>
    </ScalarVariable>
    <!-- 916 -->
    <ScalarVariable name="der(state.span[3].wdot[43])" valueReference="916" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[43]">
      <Real unit="m/s2" derivative="507"/>
    </ScalarVariable>
    <!-- 917 -->
    <ScalarVariable name="der(state.span[3].wdot[44])" valueReference="917" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[44]">
      <Real unit="m/s2" derivative="508"/>
    </ScalarVariable>
    <!-- 918 -->
    <ScalarVariable name="der(state.span[3].wdot[45])" valueReference="918" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[45]">
      <Real unit="m/s2" derivative="509"/>
    </ScalarVariable>
    <!-- 919 -->
    <ScalarVariable name="der(state.span[3].wdot[46])" valueReference="919" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[46]">
      <Real unit="m/s2" derivative="510"/>
    </ScalarVariable>
    <!-- 920 -->
    <ScalarVariable name="der(state.span[3].wdot[47])" valueReference="920" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[47]">
      <Real unit="m/s2" derivative="511"/>
    </ScalarVariable>
    <!-- 921 -->
    <ScalarVariable name="der(state.span[3].wdot[48])" valueReference="921" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[48]">
      <Real unit="m/s2" derivative="512"/>
    </ScalarVariable>
    <!-- 922 -->
    <ScalarVariable name="der(state.span[3].wdot[49])" valueReference="922" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[3].wdot[49]">
      <Real unit="m/s2" derivative="513"/>
    </ScalarVariable>
    <!-- 923 -->
    <ScalarVariable name="der(state.span[4].w[1])" valueReference="923" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[1]">
      <Real unit="m/s" derivative="514"/>
    </ScalarVariable>
    <!-- 924 -->
    <ScalarVariable name="der(state.span[4].w[2])" valueReference="924" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[2]">
      <Real unit="m/s" derivative="515"/>
    </ScalarVariable>
    <!-- 925 -->
    <ScalarVariable name="der(state.span[4].w[3])" valueReference="925" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[3]">
      <Real unit="m/s" derivative="516"/>
    </ScalarVariable>
    <!-- 926 -->
    <ScalarVariable name="der(state.span[4].w[4])" valueReference="926" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[4]">
      <Real unit="m/s" derivative="517"/>
    </ScalarVariable>
    <!-- 927 -->
    <ScalarVariable name="der(state.span[4].w[5])" valueReference="927" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[5]">
      <Real unit="m/s" derivative="518"/>
    </ScalarVariable>
    <!-- 928 -->
    <ScalarVariable name="der(state.span[4].w[6])" valueReference="928" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[6]">
      <Real unit="m/s" derivative="519"/>
    </ScalarVariable>
    <!-- 929 -->
    <ScalarVariable name="der(state.span[4].w[7])" valueReference="929" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[7]">
      <Real unit="m/s" derivative="520"/>
    </ScalarVariable>
    <!-- 930 -->
    <ScalarVariable name="der(state.span[4].w[8])" valueReference="930" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[8]">
      <Real unit="m/s" derivative="521"/>
    </ScalarVariable>
    <!-- 931 -->
    <ScalarVariable name="der(state.span[4].w[9])" valueReference="931" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[9]">
      <Real unit="m/s" derivative="522"/>
    </ScalarVariable>
    <!-- 932 -->
    <ScalarVariable name="der(state.span[4].w[10])" valueReference="932" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[10]">
      <Real unit="m/s" derivative="523"/>
    </ScalarVariable>
    <!-- 933 -->
    <ScalarVariable name="der(state.span[4].w[11])" valueReference="933" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[11]">
      <Real unit="m/s" derivative="524"/>
    </ScalarVariable>
    <!-- 934 -->
    <ScalarVariable name="der(state.span[4].w[12])" valueReference="934" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[12]">
      <Real unit="m/s" derivative="525"/>
    </ScalarVariable>
    <!-- 935 -->
    <ScalarVariable name="der(state.span[4].w[13])" valueReference="935" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[13]">
      <Real unit="m/s" derivative="526"/>
    </ScalarVariable>
    <!-- 936 -->
    <ScalarVariable name="der(state.span[4].w[14])" valueReference="936" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[14]">
      <Real unit="m/s" derivative="527"/>
    </ScalarVariable>
    <!-- 937 -->
    <ScalarVariable name="der(state.span[4].w[15])" valueReference="937" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[15]">
      <Real unit="m/s" derivative="528"/>
    </ScalarVariable>
    <!-- 938 -->
    <ScalarVariable name="der(state.span[4].w[16])" valueReference="938" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[16]">
      <Real unit="m/s" derivative="529"/>
    </ScalarVariable>
    <!-- 939 -->
    <ScalarVariable name="der(state.span[4].w[17])" valueReference="939" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[17]">
      <Real unit="m/s" derivative="530"/>
    </ScalarVariable>
    <!-- 940 -->
    <ScalarVariable name="der(state.span[4].w[18])" valueReference="940" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[18]">
      <Real unit="m/s" derivative="531"/>
    </ScalarVariable>
    <!-- 941 -->
    <ScalarVariable name="der(state.span[4].w[19])" valueReference="941" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[19]">
      <Real unit="m/s" derivative="532"/>
    </ScalarVariable>
    <!-- 942 -->
    <ScalarVariable name="der(state.span[4].w[20])" valueReference="942" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[20]">
      <Real unit="m/s" derivative="533"/>
    </ScalarVariable>
    <!-- 943 -->
    <ScalarVariable name="der(state.span[4].w[21])" valueReference="943" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[21]">
      <Real unit="m/s" derivative="534"/>
    </ScalarVariable>
    <!-- 944 -->
    <ScalarVariable name="der(state.span[4].w[22])" valueReference="944" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[22]">
      <Real unit="m/s" derivative="535"/>
    </ScalarVariable>
    <!-- 945 -->
    <ScalarVariable name="der(state.span[4].w[23])" valueReference="945" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[23]">
      <Real unit="m/s" derivative="536"/>
    </ScalarVariable>
    <!-- 946 -->
    <ScalarVariable name="der(state.span[4].w[24])" valueReference="946" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[24]">
      <Real unit="m/s" derivative="537"/>
    </ScalarVariable>
    <!-- 947 -->
    <ScalarVariable name="der(state.span[4].w[25])" valueReference="947" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[25]">
      <Real unit="m/s" derivative="538"/>
    </ScalarVariable>
    <!-- 948 -->
    <ScalarVariable name="der(state.span[4].w[26])" valueReference="948" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[26]">
      <Real unit="m/s" derivative="539"/>
    </ScalarVariable>
    <!-- 949 -->
    <ScalarVariable name="der(state.span[4].w[27])" valueReference="949" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[27]">
      <Real unit="m/s" derivative="540"/>
    </ScalarVariable>
    <!-- 950 -->
    <ScalarVariable name="der(state.span[4].w[28])" valueReference="950" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[28]">
      <Real unit="m/s" derivative="541"/>
    </ScalarVariable>
    <!-- 951 -->
    <ScalarVariable name="der(state.span[4].w[29])" valueReference="951" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[29]">
      <Real unit="m/s" derivative="542"/>
    </ScalarVariable>
    <!-- 952 -->
    <ScalarVariable name="der(state.span[4].w[30])" valueReference="952" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[30]">
      <Real unit="m/s" derivative="543"/>
    </ScalarVariable>
    <!-- 953 -->
    <ScalarVariable name="der(state.span[4].w[31])" valueReference="953" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[31]">
      <Real unit="m/s" derivative="544"/>
    </ScalarVariable>
    <!-- 954 -->
    <ScalarVariable name="der(state.span[4].w[32])" valueReference="954" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[32]">
      <Real unit="m/s" derivative="545"/>
    </ScalarVariable>
    <!-- 955 -->
    <ScalarVariable name="der(state.span[4].w[33])" valueReference="955" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[33]">
      <Real unit="m/s" derivative="546"/>
    </ScalarVariable>
    <!-- 956 -->
    <ScalarVariable name="der(state.span[4].w[34])" valueReference="956" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[34]">
      <Real unit="m/s" derivative="547"/>
    </ScalarVariable>
    <!-- 957 -->
    <ScalarVariable name="der(state.span[4].w[35])" valueReference="957" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[35]">
      <Real unit="m/s" derivative="548"/>
    </ScalarVariable>
    <!-- 958 -->
    <ScalarVariable name="der(state.span[4].w[36])" valueReference="958" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[36]">
      <Real unit="m/s" derivative="549"/>
    </ScalarVariable>
    <!-- 959 -->
    <ScalarVariable name="der(state.span[4].w[37])" valueReference="959" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[37]">
      <Real unit="m/s" derivative="550"/>
    </ScalarVariable>
    <!-- 960 -->
    <ScalarVariable name="der(state.span[4].w[38])" valueReference="960" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[38]">
      <Real unit="m/s" derivative="551"/>
    </ScalarVariable>
    <!-- 961 -->
    <ScalarVariable name="der(state.span[4].w[39])" valueReference="961" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[39]">
      <Real unit="m/s" derivative="552"/>
    </ScalarVariable>
    <!-- 962 -->
    <ScalarVariable name="der(state.span[4].w[40])" valueReference="962" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[40]">
      <Real unit="m/s" derivative="553"/>
    </ScalarVariable>
    <!-- 963 -->
    <ScalarVariable name="der(state.span[4].w[41])" valueReference="963" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[41]">
      <Real unit="m/s" derivative="554"/>
    </ScalarVariable>
    <!-- 964 -->
    <ScalarVariable name="der(state.span[4].w[42])" valueReference="964" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[42]">
      <Real unit="m/s" derivative="555"/>
    </ScalarVariable>
    <!-- 965 -->
    <ScalarVariable name="der(state.span[4].w[43])" valueReference="965" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[43]">
      <Real unit="m/s" derivative="556"/>
    </ScalarVariable>
    <!-- 966 -->
    <ScalarVariable name="der(state.span[4].w[44])" valueReference="966" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[44]">
      <Real unit="m/s" derivative="557"/>
    </ScalarVariable>
    <!-- 967 -->
    <ScalarVariable name="der(state.span[4].w[45])" valueReference="967" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[45]">
      <Real unit="m/s" derivative="558"/>
    </ScalarVariable>
    <!-- 968 -->
    <ScalarVariable name="der(state.span[4].w[46])" valueReference="968" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[46]">
      <Real unit="m/s" derivative="559"/>
    </ScalarVariable>
    <!-- 969 -->
    <ScalarVariable name="der(state.span[4].w[47])" valueReference="969" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[47]">
      <Real unit="m/s" derivative="560"/>
    </ScalarVariable>
    <!-- 970 -->
    <ScalarVariable name="der(state.span[4].w[48])" valueReference="970" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[48]">
      <Real unit="m/s" derivative="561"/>
    </ScalarVariable>
    <!-- 971 -->
    <ScalarVariable name="der(state.span[4].w[49])" valueReference="971" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].w[49]">
      <Real unit="m/s" derivative="562"/>
    </ScalarVariable>
    <!-- 972 -->
    <ScalarVariable name="der(state.span[4].wdot[1])" valueReference="972" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[1]">
      <Real unit="m/s2" derivative="563"/>
    </ScalarVariable>
    <!-- 973 -->
    <ScalarVariable name="der(state.span[4].wdot[2])" valueReference="973" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[2]">
      <Real unit="m/s2" derivative="564"/>
    </ScalarVariable>
    <!-- 974 -->
    <ScalarVariable name="der(state.span[4].wdot[3])" valueReference="974" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[3]">
      <Real unit="m/s2" derivative="565"/>
    </ScalarVariable>
    <!-- 975 -->
    <ScalarVariable name="der(state.span[4].wdot[4])" valueReference="975" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[4]">
      <Real unit="m/s2" derivative="566"/>
    </ScalarVariable>
    <!-- 976 -->
    <ScalarVariable name="der(state.span[4].wdot[5])" valueReference="976" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[5]">
      <Real unit="m/s2" derivative="567"/>
    </ScalarVariable>
    <!-- 977 -->
    <ScalarVariable name="der(state.span[4].wdot[6])" valueReference="977" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[6]">
      <Real unit="m/s2" derivative="568"/>
    </ScalarVariable>
    <!-- 978 -->
    <ScalarVariable name="der(state.span[4].wdot[7])" valueReference="978" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[7]">
      <Real unit="m/s2" derivative="569"/>
    </ScalarVariable>
    <!-- 979 -->
    <ScalarVariable name="der(state.span[4].wdot[8])" valueReference="979" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[8]">
      <Real unit="m/s2" derivative="570"/>
    </ScalarVariable>
    <!-- 980 -->
    <ScalarVariable name="der(state.span[4].wdot[9])" valueReference="980" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[9]">
      <Real unit="m/s2" derivative="571"/>
    </ScalarVariable>
    <!-- 981 -->
    <ScalarVariable name="der(state.span[4].wdot[10])" valueReference="981" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[10]">
      <Real unit="m/s2" derivative="572"/>
    </ScalarVariable>
    <!-- 982 -->
    <ScalarVariable name="der(state.span[4].wdot[11])" valueReference="982" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[11]">
      <Real unit="m/s2" derivative="573"/>
    </ScalarVariable>
    <!-- 983 -->
    <ScalarVariable name="der(state.span[4].wdot[12])" valueReference="983" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[12]">
      <Real unit="m/s2" derivative="574"/>
    </ScalarVariable>
    <!-- 984 -->
    <ScalarVariable name="der(state.span[4].wdot[13])" valueReference="984" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[13]">
      <Real unit="m/s2" derivative="575"/>
    </ScalarVariable>
    <!-- 985 -->
    <ScalarVariable name="der(state.span[4].wdot[14])" valueReference="985" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[14]">
      <Real unit="m/s2" derivative="576"/>
    </ScalarVariable>
    <!-- 986 -->
    <ScalarVariable name="der(state.span[4].wdot[15])" valueReference="986" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[15]">
      <Real unit="m/s2" derivative="577"/>
    </ScalarVariable>
    <!-- 987 -->
    <ScalarVariable name="der(state.span[4].wdot[16])" valueReference="987" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[16]">
      <Real unit="m/s2" derivative="578"/>
    </ScalarVariable>
    <!-- 988 -->
    <ScalarVariable name="der(state.span[4].wdot[17])" valueReference="988" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[17]">
      <Real unit="m/s2" derivative="579"/>
    </ScalarVariable>
    <!-- 989 -->
    <ScalarVariable name="der(state.span[4].wdot[18])" valueReference="989" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[18]">
      <Real unit="m/s2" derivative="580"/>
    </ScalarVariable>
    <!-- 990 -->
    <ScalarVariable name="der(state.span[4].wdot[19])" valueReference="990" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[19]">
      <Real unit="m/s2" derivative="581"/>
    </ScalarVariable>
    <!-- 991 -->
    <ScalarVariable name="der(state.span[4].wdot[20])" valueReference="991" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[20]">
      <Real unit="m/s2" derivative="582"/>
    </ScalarVariable>
    <!-- 992 -->
    <ScalarVariable name="der(state.span[4].wdot[21])" valueReference="992" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[21]">
      <Real unit="m/s2" derivative="583"/>
    </ScalarVariable>
    <!-- 993 -->
    <ScalarVariable name="der(state.span[4].wdot[22])" valueReference="993" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[22]">
      <Real unit="m/s2" derivative="584"/>
    </ScalarVariable>
    <!-- 994 -->
    <ScalarVariable name="der(state.span[4].wdot[23])" valueReference="994" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[23]">
      <Real unit="m/s2" derivative="585"/>
    </ScalarVariable>
    <!-- 995 -->
    <ScalarVariable name="der(state.span[4].wdot[24])" valueReference="995" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[24]">
      <Real unit="m/s2" derivative="586"/>
    </ScalarVariable>
    <!-- 996 -->
    <ScalarVariable name="der(state.span[4].wdot[25])" valueReference="996" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[25]">
      <Real unit="m/s2" derivative="587"/>
    </ScalarVariable>
    <!-- 997 -->
    <ScalarVariable name="der(state.span[4].wdot[26])" valueReference="997" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[26]">
      <Real unit="m/s2" derivative="588"/>
    </ScalarVariable>
    <!-- 998 -->
    <ScalarVariable name="der(state.span[4].wdot[27])" valueReference="998" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[27]">
      <Real unit="m/s2" derivative="589"/>
    </ScalarVariable>
    <!-- 999 -->
    <ScalarVariable name="der(state.span[4].wdot[28])" valueReference="999" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[28]">
      <Real unit="m/s2" derivative="590"/>
    </ScalarVariable>
    <!-- 1000 -->
    <ScalarVariable name="der(state.span[4].wdot[29])" valueReference="1000" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[29]">
      <Real unit="m/s2" derivative="591"/>
    </ScalarVariable>
    <!-- 1001 -->
    <ScalarVariable name="der(state.span[4].wdot[30])" valueReference="1001" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[30]">
      <Real unit="m/s2" derivative="592"/>
    </ScalarVariable>
    <!-- 1002 -->
    <ScalarVariable name="der(state.span[4].wdot[31])" valueReference="1002" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[31]">
      <Real unit="m/s2" derivative="593"/>
    </ScalarVariable>
    <!-- 1003 -->
    <ScalarVariable name="der(state.span[4].wdot[32])" valueReference="1003" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[32]">
      <Real unit="m/s2" derivative="594"/>
    </ScalarVariable>
    <!-- 1004 -->
    <ScalarVariable name="der(state.span[4].wdot[33])" valueReference="1004" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[33]">
      <Real unit="m/s2" derivative="595"/>
    </ScalarVariable>
    <!-- 1005 -->
    <ScalarVariable name="der(state.span[4].wdot[34])" valueReference="1005" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[34]">
      <Real unit="m/s2" derivative="596"/>
    </ScalarVariable>
    <!-- 1006 -->
    <ScalarVariable name="der(state.span[4].wdot[35])" valueReference="1006" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[35]">
      <Real unit="m/s2" derivative="597"/>
    </ScalarVariable>
    <!-- 1007 -->
    <ScalarVariable name="der(state.span[4].wdot[36])" valueReference="1007" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[36]">
      <Real unit="m/s2" derivative="598"/>
    </ScalarVariable>
    <!-- 1008 -->
    <ScalarVariable name="der(state.span[4].wdot[37])" valueReference="1008" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[37]">
      <Real unit="m/s2" derivative="599"/>
    </ScalarVariable>
    <!-- 1009 -->
    <ScalarVariable name="der(state.span[4].wdot[38])" valueReference="1009" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[38]">
      <Real unit="m/s2" derivative="600"/>
    </ScalarVariable>
    <!-- 1010 -->
    <ScalarVariable name="der(state.span[4].wdot[39])" valueReference="1010" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[39]">
      <Real unit="m/s2" derivative="601"/>
    </ScalarVariable>
    <!-- 1011 -->
    <ScalarVariable name="der(state.span[4].wdot[40])" valueReference="1011" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[40]">
      <Real unit="m/s2" derivative="602"/>
    </ScalarVariable>
    <!-- 1012 -->
    <ScalarVariable name="der(state.span[4].wdot[41])" valueReference="1012" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[41]">
      <Real unit="m/s2" derivative="603"/>
    </ScalarVariable>
    <!-- 1013 -->
    <ScalarVariable name="der(state.span[4].wdot[42])" valueReference="1013" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[42]">
      <Real unit="m/s2" derivative="604"/>
    </ScalarVariable>
    <!-- 1014 -->
    <ScalarVariable name="der(state.span[4].wdot[43])" valueReference="1014" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[43]">
      <Real unit="m/s2" derivative="605"/>
    </ScalarVariable>
    <!-- 1015 -->
    <ScalarVariable name="der(state.span[4].wdot[44])" valueReference="1015" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[44]">
      <Real unit="m/s2" derivative="606"/>
    </ScalarVariable>
    <!-- 1016 -->
    <ScalarVariable name="der(state.span[4].wdot[45])" valueReference="1016" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[45]">
      <Real unit="m/s2" derivative="607"/>
    </ScalarVariable>
    <!-- 1017 -->
    <ScalarVariable name="der(state.span[4].wdot[46])" valueReference="1017" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[46]">
      <Real unit="m/s2" derivative="608"/>
    </ScalarVariable>
    <!-- 1018 -->
    <ScalarVariable name="der(state.span[4].wdot[47])" valueReference="1018" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[47]">
      <Real unit="m/s2" derivative="609"/>
    </ScalarVariable>
    <!-- 1019 -->
    <ScalarVariable name="der(state.span[4].wdot[48])" valueReference="1019" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[48]">
      <Real unit="m/s2" derivative="610"/>
    </ScalarVariable>
    <!-- 1020 -->
    <ScalarVariable name="der(state.span[4].wdot[49])" valueReference="1020" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[4].wdot[49]">
      <Real unit="m/s2" derivative="611"/>
    </ScalarVariable>
    <!-- 1021 -->
    <ScalarVariable name="der(state.dancer.q)" valueReference="1021" causality="local" variability="continuous" initial="calculated" description="time derivative of state.dancer.q">
      <Real unit="rad/s" derivative="612"/>
    </ScalarVariable>
    <!-- 1022 -->
    <ScalarVariable name="der(state.dancer.qdot)" valueReference="1022" causality="local" variability="continuous" initial="calculated" description="time derivative of state.dancer.qdot">
      <Real unit="rad/s2" derivative="613"/>
    </ScalarVariable>
    <!-- 1023 -->
    <ScalarVariable name="der(state.idler2.F_lc)" valueReference="1023" causality="local" variability="continuous" initial="calculated" description="time derivative of state.idler2.F_lc">
      <Real unit="N/s" derivative="614"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="123" dependencies="206 207 209 216"/>
      <Unknown index="124" dependencies="206 207 209"/>
      <Unknown index="125" dependencies="206 207 209 216"/>
      <Unknown index="126" dependencies="112 231 232"/>
      <Unknown index="127" dependencies="244"/>
      <Unknown index="128" dependencies="256 257"/>
      <Unknown index="129" dependencies="112 244"/>
      <Unknown index="130" dependencies="112 206 244"/>
      <Unknown index="131" dependencies="112 117 206 207 209 216 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317"/>
      <Unknown index="132" dependencies="206 207 209 216"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135" dependencies="209 211 217 612 613"/>
      <Unknown index="136" dependencies="209 211 612 613"/>
      <Unknown index="137" dependencies="209 211 217 612 613"/>
      <Unknown index="138" dependencies="113 329 330"/>
      <Unknown index="139" dependencies="342"/>
      <Unknown index="140" dependencies="354 355"/>
      <Unknown index="141" dependencies="113 342"/>
      <Unknown index="142" dependencies="113 342 612"/>
      <Unknown index="143" dependencies="113 118 209 211 217 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 612 613"/>
      <Unknown index="144" dependencies="209 211 217 612 613"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147" dependencies="211 213 218 612 613"/>
      <Unknown index="148" dependencies="211 213 612 613"/>
      <Unknown index="149" dependencies="211 213 218 612 613"/>
      <Unknown index="150" dependencies="114 427 428"/>
      <Unknown index="151" dependencies="440"/>
      <Unknown index="152" dependencies="452 453"/>
      <Unknown index="153" dependencies="114 440"/>
      <Unknown index="154" dependencies="114 440 612"/>
      <Unknown index="155" dependencies="114 119 211 213 218 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 612 613"/>
      <Unknown index="156" dependencies="211 213 218 612 613"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159" dependencies="213 214 215 219"/>
      <Unknown index="160" dependencies="213 214 215"/>
      <Unknown index="161" dependencies="213 214 215 219"/>
      <Unknown index="162" dependencies="115 525 526"/>
      <Unknown index="163" dependencies="538"/>
      <Unknown index="164" dependencies="550 551"/>
      <Unknown index="165" dependencies="115 538"/>
      <Unknown index="166" dependencies="115 214 538"/>
      <Unknown index="167" dependencies="115 120 213 214 215 219 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611"/>
      <Unknown index="168" dependencies="213 214 215 219"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171" dependencies="207"/>
      <Unknown index="172" dependencies="206"/>
      <Unknown index="173" dependencies="206"/>
      <Unknown index="174" dependencies="206"/>
      <Unknown index="175" dependencies="206 207"/>
      <Unknown index="176" dependencies="110 116 121 206 207 209 216"/>
      <Unknown index="177" dependencies="209"/>
      <Unknown index="178" dependencies="208"/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies="209"/>
      <Unknown index="182" dependencies="211"/>
      <Unknown index="183" dependencies="210"/>
      <Unknown index="184" dependencies=""/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="186" dependencies="211"/>
      <Unknown index="187" dependencies="213"/>
      <Unknown index="188" dependencies="212"/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies="213"/>
      <Unknown index="192" dependencies="215"/>
      <Unknown index="193" dependencies="214"/>
      <Unknown index="194" dependencies="214"/>
      <Unknown index="195" dependencies="214"/>
      <Unknown index="196" dependencies="214 215"/>
      <Unknown index="197" dependencies="111 116 121 213 214 215 219"/>
      <Unknown index="198" dependencies="612"/>
      <Unknown index="199" dependencies="613"/>
      <Unknown index="200" dependencies="209 211 213 217 218 612 613"/>
      <Unknown index="201"/>
      <Unknown index="202" dependencies="211 213 214 215 218 219 612 613"/>
      <Unknown index="203" dependencies="211 213 214 215 218 219 612 613"/>
      <Unknown index="204" dependencies="614"/>
      <Unknown index="205" dependencies="614"/>
    </Outputs>
    <Derivatives>
      <Unknown index="615" dependencies="207"/>
      <Unknown index="616" dependencies="110 116 121 206 207 209 216"/>
      <Unknown index="617" dependencies="209"/>
      <Unknown index="618" dependencies="206 207 209 211 216 217 612 613"/>
      <Unknown index="619" dependencies="211"/>
      <Unknown index="620" dependencies="209 211 213 217 218 612 613"/>
      <Unknown index="621" dependencies="213"/>
      <Unknown index="622" dependencies="211 213 214 215 218 219 612 613"/>
      <Unknown index="623" dependencies="215"/>
      <Unknown index="624" dependencies="111 116 121 213 214 215 219"/>
      <Unknown index="625" dependencies="206 207 209 216"/>
      <Unknown index="626" dependencies="206 207 209 211 216 217 612 613"/>
      <Unknown index="627" dependencies="209 211 213 217 218 612 613"/>
      <Unknown index="628" dependencies="211 213 214 215 218 219 612 613"/>
      <Unknown index="629" dependencies="269"/>
      <Unknown index="630" dependencies="270"/>
      <Unknown index="631" dependencies="271"/>
      <Unknown index="632" dependencies="272"/>
      <Unknown index="633" dependencies="273"/>
      <Unknown index="634" dependencies="274"/>
      <Unknown index="635" dependencies="275"/>
      <Unknown index="636" dependencies="276"/>
      <Unknown index="637" dependencies="277"/>
      <Unknown index="638" dependencies="278"/>
      <Unknown index="639" dependencies="279"/>
      <Unknown index="640" dependencies="280"/>
      <Unknown index="641" dependencies="281"/>
      <Unknown index="642" dependencies="282"/>
      <Unknown index="643" dependencies="283"/>
      <Unknown index="644" dependencies="284"/>
      <Unknown index="645" dependencies="285"/>
      <Unknown index="646" dependencies="286"/>
      <Unknown index="647" dependencies="287"/>
      <Unknown index="648" dependencies="288"/>
      <Unknown index="649" dependencies="289"/>
      <Unknown index="650" dependencies="290"/>
      <Unknown index="651" dependencies="291"/>
      <Unknown index="652" dependencies="292"/>
      <Unknown index="653" dependencies="293"/>
      <Unknown index="654" dependencies="294"/>
      <Unknown index="655" dependencies="295"/>
      <Unknown index="656" dependencies="296"/>
      <Unknown index="657" dependencies="297"/>
      <Unknown index="658" dependencies="298"/>
      <Unknown index="659" dependencies="299"/>
      <Unknown index="660" dependencies="300"/>
      <Unknown index="661" dependencies="301"/>
      <Unknown index="662" dependencies="302"/>
      <Unknown index="663" dependencies="303"/>
      <Unknown index="664" dependencies="304"/>
      <Unknown index="665" dependencies="305"/>
      <Unknown index="666" dependencies="306"/>
      <Unknown index="667" dependencies="307"/>
      <Unknown index="668" dependencies="308"/>
      <Unknown index="669" dependencies="309"/>
      <Unknown index="670" dependencies="310"/>
      <Unknown index="671" dependencies="311"/>
      <Unknown index="672" dependencies="312"/>
      <Unknown index="673" dependencies="313"/>
      <Unknown index="674" dependencies="314"/>
      <Unknown index="675" dependencies="315"/>
      <Unknown index="676" dependencies="316"/>
      <Unknown index="677" dependencies="317"/>
      <Unknown index="678" dependencies="110 112 116 117 121 206 207 209 211 216 217 220 221 270 612 613"/>
      <Unknown index="679" dependencies="110 116 121 206 207 209 211 216 217 220 221 222 269 271 612 613"/>
      <Unknown index="680" dependencies="110 116 121 206 207 209 211 216 217 221 222 223 270 272 612 613"/>
      <Unknown index="681" dependencies="110 116 121 206 207 209 211 216 217 222 223 224 271 273 612 613"/>
      <Unknown index="682" dependencies="110 116 121 206 207 209 211 216 217 223 224 225 272 274 612 613"/>
      <Unknown index="683" dependencies="110 116 121 206 207 209 211 216 217 224 225 226 273 275 612 613"/>
      <Unknown index="684" dependencies="110 116 121 206 207 209 211 216 217 225 226 227 274 276 612 613"/>
      <Unknown index="685" dependencies="110 116 121 206 207 209 211 216 217 226 227 228 275 277 612 613"/>
      <Unknown index="686" dependencies="110 116 121 206 207 209 211 216 217 227 228 229 276 278 612 613"/>
      <Unknown index="687" dependencies="110 116 121 206 207 209 211 216 217 228 229 230 277 279 612 613"/>
      <Unknown index="688" dependencies="110 116 121 206 207 209 211 216 217 229 230 231 278 280 612 613"/>
      <Unknown index="689" dependencies="110 116 121 206 207 209 211 216 217 230 231 232 279 281 612 613"/>
      <Unknown index="690" dependencies="110 116 121 206 207 209 211 216 217 231 232 233 280 282 612 613"/>
      <Unknown index="691" dependencies="110 116 121 206 207 209 211 216 217 232 233 234 281 283 612 613"/>
      <Unknown index="692" dependencies="110 116 121 206 207 209 211 216 217 233 234 235 282 284 612 613"/>
      <Unknown index="693" dependencies="110 116 121 206 207 209 211 216 217 234 235 236 283 285 612 613"/>
      <Unknown index="694" dependencies="110 116 121 206 207 209 211 216 217 235 236 237 284 286 612 613"/>
      <Unknown index="695" dependencies="110 116 121 206 207 209 211 216 217 236 237 238 285 287 612 613"/>
      <Unknown index="696" dependencies="110 116 121 206 207 209 211 216 217 237 238 239 286 288 612 613"/>
      <Unknown index="697" dependencies="110 116 121 206 207 209 211 216 217 238 239 240 287 289 612 613"/>
      <Unknown index="698" dependencies="110 116 121 206 207 209 211 216 217 239 240 241 288 290 612 613"/>
      <Unknown index="699" dependencies="110 116 121 206 207 209 211 216 217 240 241 242 289 291 612 613"/>
      <Unknown index="700" dependencies="110 116 121 206 207 209 211 216 217 241 242 243 290 292 612 613"/>
      <Unknown index="701" dependencies="110 116 121 206 207 209 211 216 217 242 243 244 291 293 612 613"/>
      <Unknown index="702" dependencies="110 116 121 206 207 209 211 216 217 243 244 245 292 294 612 613"/>
      <Unknown index="703" dependencies="110 116 121 206 207 209 211 216 217 244 245 246 293 295 612 613"/>
      <Unknown index="704" dependencies="110 116 121 206 207 209 211 216 217 245 246 247 294 296 612 613"/>
      <Unknown index="705" dependencies="110 116 121 206 207 209 211 216 217 246 247 248 295 297 612 613"/>
      <Unknown index="706" dependencies="110 116 121 206 207 209 211 216 217 247 248 249 296 298 612 613"/>
      <Unknown index="707" dependencies="110 116 121 206 207 209 211 216 217 248 249 250 297 299 612 613"/>
      <Unknown index="708" dependencies="110 116 121 206 207 209 211 216 217 249 250 251 298 300 612 613"/>
      <Unknown index="709" dependencies="110 116 121 206 207 209 211 216 217 250 251 252 299 301 612 613"/>
      <Unknown index="710" dependencies="110 116 121 206 207 209 211 216 217 251 252 253 300 302 612 613"/>
      <Unknown index="711" dependencies="110 116 121 206 207 209 211 216 217 252 253 254 301 303 612 613"/>
      <Unknown index="712" dependencies="110 116 121 206 207 209 211 216 217 253 254 255 302 304 612 613"/>
      <Unknown index="713" dependencies="110 116 121 206 207 209 211 216 217 254 255 256 303 305 612 613"/>
      <Unknown index="714" dependencies="110 116 121 206 207 209 211 216 217 255 256 257 304 306 612 613"/>
      <Unknown index="715" dependencies="110 116 121 206 207 209 211 216 217 256 257 258 305 307 612 613"/>
      <Unknown index="716" dependencies="110 116 121 206 207 209 211 216 217 257 258 259 306 308 612 613"/>
      <Unknown index="717" dependencies="110 116 121 206 207 209 211 216 217 258 259 260 307 309 612 613"/>
      <Unknown index="718" dependencies="110 116 121 206 207 209 211 216 217 259 260 261 308 310 612 613"/>
      <Unknown index="719" dependencies="110 116 121 206 207 209 211 216 217 260 261 262 309 311 612 613"/>
      <Unknown index="720" dependencies="110 116 121 206 207 209 211 216 217 261 262 263 310 312 612 613"/>
      <Unknown index="721" dependencies="110 116 121 206 207 209 211 216 217 262 263 264 311 313 612 613"/>
      <Unknown index="722" dependencies="110 116 121 206 207 209 211 216 217 263 264 265 312 314 612 613"/>
      <Unknown index="723" dependencies="110 116 121 206 207 209 211 216 217 264 265 266 313 315 612 613"/>
      <Unknown index="724" dependencies="110 116 121 206 207 209 211 216 217 265 266 267 314 316 612 613"/>
      <Unknown index="725" dependencies="110 116 121 206 207 209 211 216 217 266 267 268 315 317 612 613"/>
      <Unknown index="726" dependencies="110 116 121 206 207 209 211 216 217 267 268 316 612 613"/>
      <Unknown index="727" dependencies="367"/>
      <Unknown index="728" dependencies="368"/>
      <Unknown index="729" dependencies="369"/>
      <Unknown index="730" dependencies="370"/>
      <Unknown index="731" dependencies="371"/>
      <Unknown index="732" dependencies="372"/>
      <Unknown index="733" dependencies="373"/>
      <Unknown index="734" dependencies="374"/>
      <Unknown index="735" dependencies="375"/>
      <Unknown index="736" dependencies="376"/>
      <Unknown index="737" dependencies="377"/>
      <Unknown index="738" dependencies="378"/>
      <Unknown index="739" dependencies="379"/>
      <Unknown index="740" dependencies="380"/>
      <Unknown index="741" dependencies="381"/>
      <Unknown index="742" dependencies="382"/>
      <Unknown index="743" dependencies="383"/>
      <Unknown index="744" dependencies="384"/>
      <Unknown index="745" dependencies="385"/>
      <Unknown index="746" dependencies="386"/>
      <Unknown index="747" dependencies="387"/>
      <Unknown index="748" dependencies="388"/>
      <Unknown index="749" dependencies="389"/>
      <Unknown index="750" dependencies="390"/>
      <Unknown index="751" dependencies="391"/>
      <Unknown index="752" dependencies="392"/>
      <Unknown index="753" dependencies="393"/>
      <Unknown index="754" dependencies="394"/>
      <Unknown index="755" dependencies="395"/>
      <Unknown index="756" dependencies="396"/>
      <Unknown index="757" dependencies="397"/>
      <Unknown index="758" dependencies="398"/>
      <Unknown index="759" dependencies="399"/>
      <Unknown index="760" dependencies="400"/>
      <Unknown index="761" dependencies="401"/>
      <Unknown index="762" dependencies="402"/>
      <Unknown index="763" dependencies="403"/>
      <Unknown index="764" dependencies="404"/>
      <Unknown index="765" dependencies="405"/>
      <Unknown index="766" dependencies="406"/>
      <Unknown index="767" dependencies="407"/>
      <Unknown index="768" dependencies="408"/>
      <Unknown index="769" dependencies="409"/>
      <Unknown index="770" dependencies="410"/>
      <Unknown index="771" dependencies="411"/>
      <Unknown index="772" dependencies="412"/>
      <Unknown index="773" dependencies="413"/>
      <Unknown index="774" dependencies="414"/>
      <Unknown index="775" dependencies="415"/>
      <Unknown index="776" dependencies="113 118 122 206 207 209 211 213 216 217 218 318 319 368 612 613"/>
      <Unknown index="777" dependencies="122 206 207 209 211 213 216 217 218 318 319 320 367 369 612 613"/>
      <Unknown index="778" dependencies="122 206 207 209 211 213 216 217 218 319 320 321 368 370 612 613"/>
      <Unknown index="779" dependencies="122 206 207 209 211 213 216 217 218 320 321 322 369 371 612 613"/>
      <Unknown index="780" dependencies="122 206 207 209 211 213 216 217 218 321 322 323 370 372 612 613"/>
      <Unknown index="781" dependencies="122 206 207 209 211 213 216 217 218 322 323 324 371 373 612 613"/>
      <Unknown index="782" dependencies="122 206 207 209 211 213 216 217 218 323 324 325 372 374 612 613"/>
      <Unknown index="783" dependencies="122 206 207 209 211 213 216 217 218 324 325 326 373 375 612 613"/>
      <Unknown index="784" dependencies="122 206 207 209 211 213 216 217 218 325 326 327 374 376 612 613"/>
      <Unknown index="785" dependencies="122 206 207 209 211 213 216 217 218 326 327 328 375 377 612 613"/>
      <Unknown index="786" dependencies="122 206 207 209 211 213 216 217 218 327 328 329 376 378 612 613"/>
      <Unknown index="787" dependencies="122 206 207 209 211 213 216 217 218 328 329 330 377 379 612 613"/>
      <Unknown index="788" dependencies="122 206 207 209 211 213 216 217 218 329 330 331 378 380 612 613"/>
      <Unknown index="789" dependencies="122 206 207 209 211 213 216 217 218 330 331 332 379 381 612 613"/>
      <Unknown index="790" dependencies="122 206 207 209 211 213 216 217 218 331 332 333 380 382 612 613"/>
      <Unknown index="791" dependencies="122 206 207 209 211 213 216 217 218 332 333 334 381 383 612 613"/>
      <Unknown index="792" dependencies="122 206 207 209 211 213 216 217 218 333 334 335 382 384 612 613"/>
      <Unknown index="793" dependencies="122 206 207 209 211 213 216 217 218 334 335 336 383 385 612 613"/>
      <Unknown index="794" dependencies="122 206 207 209 211 213 216 217 218 335 336 337 384 386 612 613"/>
      <Unknown index="795" dependencies="122 206 207 209 211 213 216 217 218 336 337 338 385 387 612 613"/>
      <Unknown index="796" dependencies="122 206 207 209 211 213 216 217 218 337 338 339 386 388 612 613"/>
      <Unknown index="797" dependencies="122 206 207 209 211 213 216 217 218 338 339 340 387 389 612 613"/>
      <Unknown index="798" dependencies="122 206 207 209 211 213 216 217 218 339 340 341 388 390 612 613"/>
      <Unknown index="799" dependencies="122 206 207 209 211 213 216 217 218 340 341 342 389 391 612 613"/>
      <Unknown index="800" dependencies="122 206 207 209 211 213 216 217 218 341 342 343 390 392 612 613"/>
      <Unknown index="801" dependencies="122 206 207 209 211 213 216 217 218 342 343 344 391 393 612 613"/>
      <Unknown index="802" dependencies="122 206 207 209 211 213 216 217 218 343 344 345 392 394 612 613"/>
      <Unknown index="803" dependencies="122 206 207 209 211 213 216 217 218 344 345 346 393 395 612 613"/>
      <Unknown index="804" dependencies="122 206 207 209 211 213 216 217 218 345 346 347 394 396 612 613"/>
      <Unknown index="805" dependencies="122 206 207 209 211 213 216 217 218 346 347 348 395 397 612 613"/>
      <Unknown index="806" dependencies="122 206 207 209 211 213 216 217 218 347 348 349 396 398 612 613"/>
      <Unknown index="807" dependencies="122 206 207 209 211 213 216 217 218 348 349 350 397 399 612 613"/>
      <Unknown index="808" dependencies="122 206 207 209 211 213 216 217 218 349 350 351 398 400 612 613"/>
      <Unknown index="809" dependencies="122 206 207 209 211 213 216 217 218 350 351 352 399 401 612 613"/>
      <Unknown index="810" dependencies="122 206 207 209 211 213 216 217 218 351 352 353 400 402 612 613"/>
      <Unknown index="811" dependencies="122 206 207 209 211 213 216 217 218 352 353 354 401 403 612 613"/>
      <Unknown index="812" dependencies="122 206 207 209 211 213 216 217 218 353 354 355 402 404 612 613"/>
      <Unknown index="813" dependencies="122 206 207 209 211 213 216 217 218 354 355 356 403 405 612 613"/>
      <Unknown index="814" dependencies="122 206 207 209 211 213 216 217 218 355 356 357 404 406 612 613"/>
      <Unknown index="815" dependencies="122 206 207 209 211 213 216 217 218 356 357 358 405 407 612 613"/>
      <Unknown index="816" dependencies="122 206 207 209 211 213 216 217 218 357 358 359 406 408 612 613"/>
      <Unknown index="817" dependencies="122 206 207 209 211 213 216 217 218 358 359 360 407 409 612 613"/>
      <Unknown index="818" dependencies="122 206 207 209 211 213 216 217 218 359 360 361 408 410 612 613"/>
      <Unknown index="819" dependencies="122 206 207 209 211 213 216 217 218 360 361 362 409 411 612 613"/>
      <Unknown index="820" dependencies="122 206 207 209 211 213 216 217 218 361 362 363 410 412 612 613"/>
      <Unknown index="821" dependencies="122 206 207 209 211 213 216 217 218 362 363 364 411 413 612 613"/>
      <Unknown index="822" dependencies="122 206 207 209 211 213 216 217 218 363 364 365 412 414 612 613"/>
      <Unknown index="823" dependencies="122 206 207 209 211 213 216 217 218 364 365 366 413 415 612 613"/>
      <Unknown index="824" dependencies="122 206 207 209 211 213 216 217 218 365 366 414 612 613"/>
      <Unknown index="825" dependencies="465"/>
      <Unknown index="826" dependencies="466"/>
      <Unknown index="827" dependencies="467"/>
      <Unknown index="828" dependencies="468"/>
      <Unknown index="829" dependencies="469"/>
      <Unknown index="830" dependencies="470"/>
      <Unknown index="831" dependencies="471"/>
      <Unknown index="832" dependencies="472"/>
      <Unknown index="833" dependencies="473"/>
      <Unknown index="834" dependencies="474"/>
      <Unknown index="835" dependencies="475"/>
      <Unknown index="836" dependencies="476"/>
      <Unknown index="837" dependencies="477"/>
      <Unknown index="838" dependencies="478"/>
      <Unknown index="839" dependencies="479"/>
      <Unknown index="840" dependencies="480"/>
      <Unknown index="841" dependencies="481"/>
      <Unknown index="842" dependencies="482"/>
      <Unknown index="843" dependencies="483"/>
      <Unknown index="844" dependencies="484"/>
      <Unknown index="845" dependencies="485"/>
      <Unknown index="846" dependencies="486"/>
      <Unknown index="847" dependencies="487"/>
      <Unknown index="848" dependencies="488"/>
      <Unknown index="849" dependencies="489"/>
      <Unknown index="850" dependencies="490"/>
      <Unknown index="851" dependencies="491"/>
      <Unknown index="852" dependencies="492"/>
      <Unknown index="853" dependencies="493"/>
      <Unknown index="854" dependencies="494"/>
      <Unknown index="855" dependencies="495"/>
      <Unknown index="856" dependencies="496"/>
      <Unknown index="857" dependencies="497"/>
      <Unknown index="858" dependencies="498"/>
      <Unknown index="859" dependencies="499"/>
      <Unknown index="860" dependencies="500"/>
      <Unknown index="861" dependencies="501"/>
      <Unknown index="862" dependencies="502"/>
      <Unknown index="863" dependencies="503"/>
      <Unknown index="864" dependencies="504"/>
      <Unknown index="865" dependencies="505"/>
      <Unknown index="866" dependencies="506"/>
      <Unknown index="867" dependencies="507"/>
      <Unknown index="868" dependencies="508"/>
      <Unknown index="869" dependencies="509"/>
      <Unknown index="870" dependencies="510"/>
      <Unknown index="871" dependencies="511"/>
      <Unknown index="872" dependencies="512"/>
      <Unknown index="873" dependencies="513"/>
      <Unknown index="874" dependencies="114 119 122 209 211 213 214 215 217 218 219 416 417 466 612 613"/>
      <Unknown index="875" dependencies="122 209 211 213 214 215 217 218 219 416 417 418 465 467 612 613"/>
      <Unknown index="876" dependencies="122 209 211 213 214 215 217 218 219 417 418 419 466 468 612 613"/>
      <Unknown index="877" dependencies="122 209 211 213 214 215 217 218 219 418 419 420 467 469 612 613"/>
      <Unknown index="878" dependencies="122 209 211 213 214 215 217 218 219 419 420 421 468 470 612 613"/>
      <Unknown index="879" dependencies="122 209 211 213 214 215 217 218 219 420 421 422 469 471 612 613"/>
      <Unknown index="880" dependencies="122 209 211 213 214 215 217 218 219 421 422 423 470 472 612 613"/>
      <Unknown index="881" dependencies="122 209 211 213 214 215 217 218 219 422 423 424 471 473 612 613"/>
      <Unknown index="882" dependencies="122 209 211 213 214 215 217 218 219 423 424 425 472 474 612 613"/>
      <Unknown index="883" dependencies="122 209 211 213 214 215 217 218 219 424 425 426 473 475 612 613"/>
      <Unknown index="884" dependencies="122 209 211 213 214 215 217 218 219 425 426 427 474 476 612 613"/>
      <Unknown index="885" dependencies="122 209 211 213 214 215 217 218 219 426 427 428 475 477 612 613"/>
      <Unknown index="886" dependencies="122 209 211 213 214 215 217 218 219 427 428 429 476 478 612 613"/>
      <Unknown index="887" dependencies="122 209 211 213 214 215 217 218 219 428 429 430 477 479 612 613"/>
      <Unknown index="888" dependencies="122 209 211 213 214 215 217 218 219 429 430 431 478 480 612 613"/>
      <Unknown index="889" dependencies="122 209 211 213 214 215 217 218 219 430 431 432 479 481 612 613"/>
      <Unknown index="890" dependencies="122 209 211 213 214 215 217 218 219 431 432 433 480 482 612 613"/>
      <Unknown index="891" dependencies="122 209 211 213 214 215 217 218 219 432 433 434 481 483 612 613"/>
      <Unknown index="892" dependencies="122 209 211 213 214 215 217 218 219 433 434 435 482 484 612 613"/>
      <Unknown index="893" dependencies="122 209 211 213 214 215 217 218 219 434 435 436 483 485 612 613"/>
      <Unknown index="894" dependencies="122 209 211 213 214 215 217 218 219 435 436 437 484 486 612 613"/>
      <Unknown index="895" dependencies="122 209 211 213 214 215 217 218 219 436 437 438 485 487 612 613"/>
      <Unknown index="896" dependencies="122 209 211 213 214 215 217 218 219 437 438 439 486 488 612 613"/>
      <Unknown index="897" dependencies="122 209 211 213 214 215 217 218 219 438 439 440 487 489 612 613"/>
      <Unknown index="898" dependencies="122 209 211 213 214 215 217 218 219 439 440 441 488 490 612 613"/>
      <Unknown index="899" dependencies="122 209 211 213 214 215 217 218 219 440 441 442 489 491 612 613"/>
      <Unknown index="900" dependencies="122 209 211 213 214 215 217 218 219 441 442 443 490 492 612 613"/>
      <Unknown index="901" dependencies="122 209 211 213 214 215 217 218 219 442 443 444 491 493 612 613"/>
      <Unknown index="902" dependencies="122 209 211 213 214 215 217 218 219 443 444 445 492 494 612 613"/>
      <Unknown index="903" dependencies="122 209 211 213 214 215 217 218 219 444 445 446 493 495 612 613"/>
      <Unknown index="904" dependencies="122 209 211 213 214 215 217 218 219 445 446 447 494 496 612 613"/>
      <Unknown index="905" dependencies="122 209 211 213 214 215 217 218 219 446 447 448 495 497 612 613"/>
      <Unknown index="906" dependencies="122 209 211 213 214 215 217 218 219 447 448 449 496 498 612 613"/>
      <Unknown index="907" dependencies="122 209 211 213 214 215 217 218 219 448 449 450 497 499 612 613"/>
      <Unknown index="908" dependencies="122 209 211 213 214 215 217 218 219 449 450 451 498 500 612 613"/>
      <Unknown index="909" dependencies="122 209 211 213 214 215 217 218 219 450 451 452 499 501 612 613"/>
      <Unknown index="910" dependencies="122 209 211 213 214 215 217 218 219 451 452 453 500 502 612 613"/>
      <Unknown index="911" dependencies="122 209 211 213 214 215 217 218 219 452 453 454 501 503 612 613"/>
      <Unknown index="912" dependencies="122 209 211 213 214 215 217 218 219 453 454 455 502 504 612 613"/>
      <Unknown index="913" dependencies="122 209 211 213 214 215 217 218 219 454 455 456 503 505 612 613"/>
      <Unknown index="914" dependencies="122 209 211 213 214 215 217 218 219 455 456 457 504 506 612 613"/>
      <Unknown index="915" dependencies="122 209 211 213 214 215 217 218 219 456 457 458 505 507 612 613"/>
      <Unknown index="916" dependencies="122 209 211 213 214 215 217 218 219 457 458 459 506 508 612 613"/>
      <Unknown index="917" dependencies="122 209 211 213 214 215 217 218 219 458 459 460 507 509 612 613"/>
      <Unknown index="918" dependencies="122 209 211 213 214 215 217 218 219 459 460 461 508 510 612 613"/>
      <Unknown index="919" dependencies="122 209 211 213 214 215 217 218 219 460 461 462 509 511 612 613"/>
      <Unknown index="920" dependencies="122 209 211 213 214 215 217 218 219 461 462 463 510 512 612 613"/>
      <Unknown index="921" dependencies="122 209 211 213 214 215 217 218 219 462 463 464 511 513 612 613"/>
      <Unknown index="922" dependencies="122 209 211 213 214 215 217 218 219 463 464 512 612 613"/>
      <Unknown index="923" dependencies="563"/>
      <Unknown index="924" dependencies="564"/>
      <Unknown index="925" dependencies="565"/>
      <Unknown index="926" dependencies="566"/>
      <Unknown index="927" dependencies="567"/>
      <Unknown index="928" dependencies="568"/>
      <Unknown index="929" dependencies="569"/>
      <Unknown index="930" dependencies="570"/>
      <Unknown index="931" dependencies="571"/>
      <Unknown index="932" dependencies="572"/>
      <Unknown index="933" dependencies="573"/>
      <Unknown index="934" dependencies="574"/>
      <Unknown index="935" dependencies="575"/>
      <Unknown index="936" dependencies="576"/>
      <Unknown index="937" dependencies="577"/>
      <Unknown index="938" dependencies="578"/>
      <Unknown index="939" dependencies="579"/>
      <Unknown index="940" dependencies="580"/>
      <Unknown index="941" dependencies="581"/>
      <Unknown index="942" dependencies="582"/>
      <Unknown index="943" dependencies="583"/>
      <Unknown index="944" dependencies="584"/>
      <Unknown index="945" dependencies="585"/>
      <Unknown index="946" dependencies="586"/>
      <Unknown index="947" dependencies="587"/>
      <Unknown index="948" dependencies="588"/>
      <Unknown index="949" dependencies="589"/>
      <Unknown index="950" dependencies="590"/>
      <Unknown index="951" dependencies="591"/>
      <Unknown index="952" dependencies="592"/>
      <Unknown index="953" dependencies="593"/>
      <Unknown index="954" dependencies="594"/>
      <Unknown index="955" dependencies="595"/>
      <Unknown index="956" dependencies="596"/>
      <Unknown index="957" dependencies="597"/>
      <Unknown index="958" dependencies="598"/>
      <Unknown index="959" dependencies="599"/>
      <Unknown index="960" dependencies="600"/>
      <Unknown index="961" dependencies="601"/>
      <Unknown index="962" dependencies="602"/>
      <Unknown index="963" dependencies="603"/>
      <Unknown index="964" dependencies="604"/>
      <Unknown index="965" dependencies="605"/>
      <Unknown index="966" dependencies="606"/>
      <Unknown index="967" dependencies="607"/>
      <Unknown index="968" dependencies="608"/>
      <Unknown index="969" dependencies="609"/>
      <Unknown index="970" dependencies="610"/>
      <Unknown index="971" dependencies="611"/>
      <Unknown index="972" dependencies="111 115 116 120 121 211 213 214 215 218 219 514 515 564 612 613"/>
      <Unknown index="973" dependencies="111 116 121 211 213 214 215 218 219 514 515 516 563 565 612 613"/>
      <Unknown index="974" dependencies="111 116 121 211 213 214 215 218 219 515 516 517 564 566 612 613"/>
      <Unknown index="975" dependencies="111 116 121 211 213 214 215 218 219 516 517 518 565 567 612 613"/>
      <Unknown index="976" dependencies="111 116 121 211 213 214 215 218 219 517 518 519 566 568 612 613"/>
      <Unknown index="977" dependencies="111 116 121 211 213 214 215 218 219 518 519 520 567 569 612 613"/>
      <Unknown index="978" dependencies="111 116 121 211 213 214 215 218 219 519 520 521 568 570 612 613"/>
      <Unknown index="979" dependencies="111 116 121 211 213 214 215 218 219 520 521 522 569 571 612 613"/>
      <Unknown index="980" dependencies="111 116 121 211 213 214 215 218 219 521 522 523 570 572 612 613"/>
      <Unknown index="981" dependencies="111 116 121 211 213 214 215 218 219 522 523 524 571 573 612 613"/>
      <Unknown index="982" dependencies="111 116 121 211 213 214 215 218 219 523 524 525 572 574 612 613"/>
      <Unknown index="983" dependencies="111 116 121 211 213 214 215 218 219 524 525 526 573 575 612 613"/>
      <Unknown index="984" dependencies="111 116 121 211 213 214 215 218 219 525 526 527 574 576 612 613"/>
      <Unknown index="985" dependencies="111 116 121 211 213 214 215 218 219 526 527 528 575 577 612 613"/>
      <Unknown index="986" dependencies="111 116 121 211 213 214 215 218 219 527 528 529 576 578 612 613"/>
      <Unknown index="987" dependencies="111 116 121 211 213 214 215 218 219 528 529 530 577 579 612 613"/>
      <Unknown index="988" dependencies="111 116 121 211 213 214 215 218 219 529 530 531 578 580 612 613"/>
      <Unknown index="989" dependencies="111 116 121 211 213 214 215 218 219 530 531 532 579 581 612 613"/>
      <Unknown index="990" dependencies="111 116 121 211 213 214 215 218 219 531 532 533 580 582 612 613"/>
      <Unknown index="991" dependencies="111 116 121 211 213 214 215 218 219 532 533 534 581 583 612 613"/>
      <Unknown index="992" dependencies="111 116 121 211 213 214 215 218 219 533 534 535 582 584 612 613"/>
      <Unknown index="993" dependencies="111 116 121 211 213 214 215 218 219 534 535 536 583 585 612 613"/>
      <Unknown index="994" dependencies="111 116 121 211 213 214 215 218 219 535 536 537 584 586 612 613"/>
      <Unknown index="995" dependencies="111 116 121 211 213 214 215 218 219 536 537 538 585 587 612 613"/>
      <Unknown index="996" dependencies="111 116 121 211 213 214 215 218 219 537 538 539 586 588 612 613"/>
      <Unknown index="997" dependencies="111 116 121 211 213 214 215 218 219 538 539 540 587 589 612 613"/>
      <Unknown index="998" dependencies="111 116 121 211 213 214 215 218 219 539 540 541 588 590 612 613"/>
      <Unknown index="999" dependencies="111 116 121 211 213 214 215 218 219 540 541 542 589 591 612 613"/>
      <Unknown index="1000" dependencies="111 116 121 211 213 214 215 218 219 541 542 543 590 592 612 613"/>
      <Unknown index="1001" dependencies="111 116 121 211 213 214 215 218 219 542 543 544 591 593 612 613"/>
      <Unknown index="1002" dependencies="111 116 121 211 213 214 215 218 219 543 544 545 592 594 612 613"/>
      <Unknown index="1003" dependencies="111 116 121 211 213 214 215 218 219 544 545 546 593 595 612 613"/>
      <Unknown index="1004" dependencies="111 116 121 211 213 214 215 218 219 545 546 547 594 596 612 613"/>
      <Unknown index="1005" dependencies="111 116 121 211 213 214 215 218 219 546 547 548 595 597 612 613"/>
      <Unknown index="1006" dependencies="111 116 121 211 213 214 215 218 219 547 548 549 596 598 612 613"/>
      <Unknown index="1007" dependencies="111 116 121 211 213 214 215 218 219 548 549 550 597 599 612 613"/>
      <Unknown index="1008" dependencies="111 116 121 211 213 214 215 218 219 549 550 551 598 600 612 613"/>
      <Unknown index="1009" dependencies="111 116 121 211 213 214 215 218 219 550 551 552 599 601 612 613"/>
      <Unknown index="1010" dependencies="111 116 121 211 213 214 215 218 219 551 552 553 600 602 612 613"/>
      <Unknown index="1011" dependencies="111 116 121 211 213 214 215 218 219 552 553 554 601 603 612 613"/>
      <Unknown index="1012" dependencies="111 116 121 211 213 214 215 218 219 553 554 555 602 604 612 613"/>
      <Unknown index="1013" dependencies="111 116 121 211 213 214 215 218 219 554 555 556 603 605 612 613"/>
      <Unknown index="1014" dependencies="111 116 121 211 213 214 215 218 219 555 556 557 604 606 612 613"/>
      <Unknown index="1015" dependencies="111 116 121 211 213 214 215 218 219 556 557 558 605 607 612 613"/>
      <Unknown index="1016" dependencies="111 116 121 211 213 214 215 218 219 557 558 559 606 608 612 613"/>
      <Unknown index="1017" dependencies="111 116 121 211 213 214 215 218 219 558 559 560 607 609 612 613"/>
      <Unknown index="1018" dependencies="111 116 121 211 213 214 215 218 219 559 560 561 608 610 612 613"/>
      <Unknown index="1019" dependencies="111 116 121 211 213 214 215 218 219 560 561 562 609 611 612 613"/>
      <Unknown index="1020" dependencies="111 116 121 211 213 214 215 218 219 561 562 610 612 613"/>
      <Unknown index="1021" dependencies="613"/>
      <Unknown index="1022" dependencies="122 209 211 213 217 218 612 613"/>
      <Unknown index="1023" dependencies="211 213 214 215 218 219 612 613 614"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
