<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="r2r_one_span" guid="{eb92587d-3aaa-f890-8284-643cccef672b}" description="Unwinder and rewinder with one free span (thesis chapter 3; L = 1.0 m assumed, not in table 3.1)" generationTool="r2r-web 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="4">
  <ModelExchange modelIdentifier="r2r_one_span" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="r2r_one_span" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <ScalarVariable name="unwinder.R0" valueReference="21" causality="parameter" variability="fixed" initial="exact" description="initial radius">
      <Real unit="m" min="0" start="0.15"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="unwinder.e" valueReference="22" causality="parameter" variability="fixed" initial="exact" description="eccentricity (out-of-roundness) of the roll">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="unwinder.C" valueReference="23" causality="parameter" variability="tunable" initial="exact" description="Coulomb friction torque">
      <Real unit="N.m" min="0" start="0.004"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="unwinder.b_v" valueReference="24" causality="parameter" variability="tunable" initial="exact" description="viscous friction coefficient">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="unwinder.Rc" valueReference="25" causality="parameter" variability="fixed" initial="exact" description="core radius">
      <Real unit="m" min="0" start="0.04"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="unwinder.rho_r" valueReference="26" causality="parameter" variability="fixed" initial="exact" description="core density">
      <Real unit="kg/m3" min="0" start="8050"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="unwinder.W" valueReference="27" causality="parameter" variability="fixed" initial="exact" description="roll width">
      <Real unit="m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="rewinder.R0" valueReference="28" causality="parameter" variability="fixed" initial="exact" description="initial radius">
      <Real unit="m" min="0" start="0.04"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="rewinder.e" valueReference="29" causality="parameter" variability="fixed" initial="exact" description="eccentricity (out-of-roundness) of the roll">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="rewinder.C" valueReference="30" causality="parameter" variability="tunable" initial="exact" description="Coulomb friction torque">
      <Real unit="N.m" min="0" start="0.002"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="rewinder.b_v" valueReference="31" causality="parameter" variability="tunable" initial="exact" description="viscous friction coefficient">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="rewinder.Rc" valueReference="32" causality="parameter" variability="fixed" initial="exact" description="core radius">
      <Real unit="m" min="0" start="0.04"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="rewinder.rho_r" valueReference="33" causality="parameter" variability="fixed" initial="exact" description="core density">
      <Real unit="kg/m3" min="0" start="8050"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="rewinder.W" valueReference="34" causality="parameter" variability="fixed" initial="exact" description="roll width">
      <Real unit="m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="span[1].L" valueReference="35" causality="parameter" variability="fixed" initial="exact" description="free length of the span">
      <Real unit="m" min="0" start="1"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="span[1].a0" valueReference="36" causality="parameter" variability="fixed" initial="exact" description="initial displacement amplitude a0*sin(a0_mode*pi*x/L)">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="span[1].a0_mode" valueReference="37" causality="parameter" variability="fixed" initial="exact" description="mode number of the initial displacement">
      <Integer min="1" start="1"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="span[1].b0" valueReference="38" causality="parameter" variability="fixed" initial="exact" description="initial velocity amplitude b0*exp(x/L)*sin(pi*x/L)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="span[1].g_v" valueReference="39" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the transport speed (downstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="span[1].g_c" valueReference="40" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the wave speed (downstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="span[1].g_v_up" valueReference="41" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the transport speed (upstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="span[1].g_c_up" valueReference="42" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the wave speed (upstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="span[1].x_probe" valueReference="43" causality="parameter" variability="tunable" initial="exact" description="position of the movable displacement sensor, fraction of L">
      <Real unit="1" min="0" max="1" start="0.5"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="unwinder.tau" valueReference="44" causality="input" variability="continuous" description="motor torque (control_mode = 0; ignored with control_mode = 1)">
      <Real unit="N.m" start="-4.5"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="rewinder.tau" valueReference="45" causality="input" variability="continuous" description="motor torque (control_mode = 0; ignored with control_mode = 1)">
      <Real unit="N.m" start="1.2"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="span[1].disturbance" valueReference="46" causality="input" variability="continuous" description="transverse displacement imposed at the span&apos;s upstream end">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="v_ref" valueReference="47" causality="input" variability="continuous" description="speed set-point (control_mode = 1) or prescribed speed (r2r_coupled = false)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="span[1].disturbance_rate" valueReference="48" causality="input" variability="continuous" description="rate of the disturbance, added to its input derivative (for Model Exchange, which has none)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="v_ref_rate" valueReference="49" causality="input" variability="continuous" description="rate of v_ref, added to its input derivative (for Model Exchange, which has none): the speed law&apos;s feed-forward and the prescribed acceleration">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="span[1].T" valueReference="50" causality="output" variability="continuous" initial="calculated" description="transmitted tension">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="span[1].v" valueReference="51" causality="output" variability="continuous" initial="calculated" description="transport speed">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="span[1].v_star" valueReference="52" causality="output" variability="continuous" initial="calculated" description="dimensionless speed abs(v)/max(c, 1e-9 m/s); &gt;= 1 is supercritical">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="span[1].w_25" valueReference="53" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.25 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="span[1].w_50" valueReference="54" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.5 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="span[1].w_75" valueReference="55" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.75 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="span[1].w_probe" valueReference="56" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = x_probe*L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="span[1].w_50_rel" valueReference="57" causality="output" variability="continuous" initial="calculated" description="mid-span displacement relative to the chord between the contact points">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="span[1].E" valueReference="58" causality="output" variability="continuous" initial="calculated" description="vibration energy of the span">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="span[1].f1" valueReference="59" causality="output" variability="continuous" initial="calculated" description="first natural frequency at the current v, T (0 when slack or supercritical)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="span[1].slack" valueReference="60" causality="output" variability="discrete" initial="calculated" description="true while the span carries no tension">
      <Boolean/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="unwinder.omega" valueReference="61" causality="output" variability="continuous" initial="calculated" description="angular speed">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="unwinder.theta" valueReference="62" causality="output" variability="continuous" initial="calculated" description="angle turned since the start">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="unwinder.R" valueReference="63" causality="output" variability="continuous" initial="calculated" description="radius">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="unwinder.J" valueReference="64" causality="output" variability="continuous" initial="calculated" description="moment of inertia">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="unwinder.V" valueReference="65" causality="output" variability="continuous" initial="calculated" description="surface speed R*omega">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="unwinder.tau_motor" valueReference="66" causality="output" variability="continuous" initial="calculated" description="motor torque actually applied">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="rewinder.omega" valueReference="67" causality="output" variability="continuous" initial="calculated" description="angular speed">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="rewinder.theta" valueReference="68" causality="output" variability="continuous" initial="calculated" description="angle turned since the start">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="rewinder.R" valueReference="69" causality="output" variability="continuous" initial="calculated" description="radius">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="rewinder.J" valueReference="70" causality="output" variability="continuous" initial="calculated" description="moment of inertia">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="rewinder.V" valueReference="71" causality="output" variability="continuous" initial="calculated" description="surface speed R*omega">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="rewinder.tau_motor" valueReference="72" causality="output" variability="continuous" initial="calculated" description="motor torque actually applied">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="state.unwinder.theta" valueReference="73" causality="local" variability="continuous" initial="calculated" description="angle of roll unwinder (MODEL.md §4)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="state.unwinder.Omega" valueReference="74" causality="local" variability="continuous" initial="calculated" description="angular speed of roll unwinder (MODEL.md §4)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="state.rewinder.theta" valueReference="75" causality="local" variability="continuous" initial="calculated" description="angle of roll rewinder (MODEL.md §4)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="state.rewinder.Omega" valueReference="76" causality="local" variability="continuous" initial="calculated" description="angular speed of roll rewinder (MODEL.md §4)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="state.span[1].T_elastic" valueReference="77" causality="local" variability="continuous" initial="calculated" description="elastic tension of span[1] (MODEL.md §4)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="state.span[1].w[1]" valueReference="78" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 1">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="state.span[1].w[2]" valueReference="79" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 2">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="state.span[1].w[3]" valueReference="80" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 3">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="state.span[1].w[4]" valueReference="81" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 4">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="state.span[1].w[5]" valueReference="82" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 5">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="state.span[1].w[6]" valueReference="83" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 6">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="state.span[1].w[7]" valueReference="84" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 7">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="state.span[1].w[8]" valueReference="85" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 8">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="state.span[1].w[9]" valueReference="86" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 9">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="state.span[1].w[10]" valueReference="87" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 10">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="state.span[1].w[11]" valueReference="88" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 11">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="state.span[1].w[12]" valueReference="89" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 12">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="state.span[1].w[13]" valueReference="90" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 13">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="state.span[1].w[14]" valueReference="91" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 14">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="state.span[1].w[15]" valueReference="92" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 15">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="state.span[1].w[16]" valueReference="93" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 16">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="state.span[1].w[17]" valueReference="94" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 17">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="state.span[1].w[18]" valueReference="95" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 18">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="state.span[1].w[19]" valueReference="96" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 19">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="state.span[1].w[20]" valueReference="97" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 20">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="state.span[1].w[21]" valueReference="98" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 21">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="state.span[1].w[22]" valueReference="99" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 22">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="state.span[1].w[23]" valueReference="100" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 23">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="state.span[1].w[24]" valueReference="101" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 24">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="state.span[1].w[25]" valueReference="102" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 25">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="state.span[1].w[26]" valueReference="103" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 26">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="state.span[1].w[27]" valueReference="104" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 27">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="state.span[1].w[28]" valueReference="105" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 28">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="state.span[1].w[29]" valueReference="106" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 29">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="state.span[1].w[30]" valueReference="107" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 30">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="state.span[1].w[31]" valueReference="108" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 31">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="state.span[1].w[32]" valueReference="109" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 32">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="state.span[1].w[33]" valueReference="110" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 33">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="state.span[1].w[34]" valueReference="111" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 34">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="state.span[1].w[35]" valueReference="112" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 35">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="state.span[1].w[36]" valueReference="113" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 36">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="state.span[1].w[37]" valueReference="114" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 37">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="state.span[1].w[38]" valueReference="115" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 38">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="state.span[1].w[39]" valueReference="116" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 39">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="state.span[1].w[40]" valueReference="117" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 40">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="state.span[1].w[41]" valueReference="118" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 41">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="state.span[1].w[42]" valueReference="119" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 42">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="state.span[1].w[43]" valueReference="120" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 43">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="state.span[1].w[44]" valueReference="121" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 44">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="state.span[1].w[45]" valueReference="122" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 45">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="state.span[1].w[46]" valueReference="123" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 46">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="state.span[1].w[47]" valueReference="124" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 47">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="state.span[1].w[48]" valueReference="125" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 48">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="state.span[1].w[49]" valueReference="126" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 49">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="state.span[1].wdot[1]" valueReference="127" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 1">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="state.span[1].wdot[2]" valueReference="128" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 2">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="state.span[1].wdot[3]" valueReference="129" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 3">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="state.span[1].wdot[4]" valueReference="130" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 4">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="state.span[1].wdot[5]" valueReference="131" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 5">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="state.span[1].wdot[6]" valueReference="132" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 6">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="state.span[1].wdot[7]" valueReference="133" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 7">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="state.span[1].wdot[8]" valueReference="134" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 8">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="state.span[1].wdot[9]" valueReference="135" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 9">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="state.span[1].wdot[10]" valueReference="136" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 10">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="state.span[1].wdot[11]" valueReference="137" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 11">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="state.span[1].wdot[12]" valueReference="138" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 12">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="state.span[1].wdot[13]" valueReference="139" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 13">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="state.span[1].wdot[14]" valueReference="140" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 14">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="state.span[1].wdot[15]" valueReference="141" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 15">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="state.span[1].wdot[16]" valueReference="142" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 16">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="state.span[1].wdot[17]" valueReference="143" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 17">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="state.span[1].wdot[18]" valueReference="144" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 18">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="state.span[1].wdot[19]" valueReference="145" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 19">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="state.span[1].wdot[20]" valueReference="146" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 20">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="state.span[1].wdot[21]" valueReference="147" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 21">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="state.span[1].wdot[22]" valueReference="148" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 22">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="state.span[1].wdot[23]" valueReference="149" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 23">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="state.span[1].wdot[24]" valueReference="150" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 24">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="state.span[1].wdot[25]" valueReference="151" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 25">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="state.span[1].wdot[26]" valueReference="152" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 26">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="state.span[1].wdot[27]" valueReference="153" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 27">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="state.span[1].wdot[28]" valueReference="154" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 28">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="state.span[1].wdot[29]" valueReference="155" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 29">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="state.span[1].wdot[30]" valueReference="156" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 30">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="state.span[1].wdot[31]" valueReference="157" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 31">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="state.span[1].wdot[32]" valueReference="158" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 32">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="state.span[1].wdot[33]" valueReference="159" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 33">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="state.span[1].wdot[34]" valueReference="160" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 34">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="state.span[1].wdot[35]" valueReference="161" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 35">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="state.span[1].wdot[36]" valueReference="162" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 36">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="state.span[1].wdot[37]" valueReference="163" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 37">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="state.span[1].wdot[38]" valueReference="164" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 38">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="state.span[1].wdot[39]" valueReference="165" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 39">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="state.span[1].wdot[40]" valueReference="166" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 40">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="state.span[1].wdot[41]" valueReference="167" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 41">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="state.span[1].wdot[42]" valueReference="168" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 42">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="state.span[1].wdot[43]" valueReference="169" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 43">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="state.span[1].wdot[44]" valueReference="170" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 44">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="state.span[1].wdot[45]" valueReference="171" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 45">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="state.span[1].wdot[46]" valueReference="172" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 46">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="state.span[1].wdot[47]" valueReference="173" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 47">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="state.span[1].wdot[48]" valueReference="174" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 48">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="state.span[1].wdot[49]" valueReference="175" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 49">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="der(state.unwinder.theta)" valueReference="176" causality="local" variability="continuous" initial="calculated" description="time derivative of state.unwinder.theta">
      <Real unit="rad/s" derivative="73"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="der(state.unwinder.Omega)" valueReference="177" causality="local" variability="continuous" initial="calculated" description="time derivative of state.unwinder.Omega">
      <Real unit="rad/s2" derivative="74"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="der(state.rewinder.theta)" valueReference="178" causality="local" variability="continuous" initial="calculated" description="time derivative of state.rewinder.theta">
      <Real unit="rad/s" derivative="75"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="der(state.rewinder.Omega)" valueReference="179" causality="local" variability="continuous" initial="calculated" description="time derivative of state.rewinder.Omega">
      <Real unit="rad/s2" derivative="76"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="der(state.span[1].T_elastic)" valueReference="180" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].T_elastic">
      <Real unit="N/s" derivative="77"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="der(state.span[1].w[1])" valueReference="181" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[1]">
      <Real unit="m/s" derivative="78"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="der(state.span[1].w[2])" valueReference="182" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[2]">
      <Real unit="m/s" derivative="79"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="der(state.span[1].w[3])" valueReference="183" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[3]">
      <Real unit="m/s" derivative="80"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="der(state.span[1].w[4])" valueReference="184" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[4]">
      <Real unit="m/s" derivative="81"/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="der(state.span[1].w[5])" valueReference="185" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[5]">
      <Real unit="m/s" derivative="82"/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="der(state.span[1].w[6])" valueReference="186" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[6]">
      <Real unit="m/s" derivative="83"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="der(state.span[1].w[7])" valueReference="187" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[7]">
      <Real unit="m/s" derivative="84"/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="der(state.span[1].w[8])" valueReference="188" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[8]">
      <Real unit="m/s" derivative="85"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="der(state.span[1].w[9])" valueReference="189" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[9]">
      <Real unit="m/s" derivative="86"/>
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="der(state.span[1].w[10])" valueReference="190" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[10]">
      <Real unit="m/s" derivative="87"/>
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="der(state.span[1].w[11])" valueReference="191" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[11]">
      <Real unit="m/s" derivative="88"/>
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="der(state.span[1].w[12])" valueReference="192" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[12]">
      <Real unit="m/s" derivative="89"/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="der(state.span[1].w[13])" valueReference="193" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[13]">
      <Real unit="m/s" derivative="90"/>
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="der(state.span[1].w[14])" valueReference="194" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[14]">
      <Real unit="m/s" derivative="91"/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="der(state.span[1].w[15])" valueReference="195" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[15]">
      <Real unit="m/s" derivative="92"/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="der(state.span[1].w[16])" valueReference="196" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[16]">
      <Real unit="m/s" derivative="93"/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="der(state.span[1].w[17])" valueReference="197" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[17]">
      <Real unit="m/s" derivative="94"/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="der(state.span[1].w[18])" valueReference="198" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[18]">
      <Real unit="m/s" derivative="95"/>
    </ScalarVariable>
    <!-- 199 -->
    <ScalarVariable name="der(state.span[1].w[19])" valueReference="199" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[19]">
      <Real unit="m/s" derivative="96"/>
    </ScalarVariable>
    <!-- 200 -->
    <ScalarVariable name="der(state.span[1].w[20])" valueReference="200" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[20]">
      <Real unit="m/s" derivative="97"/>
    </ScalarVariable>
    <!-- 201 -->
    <ScalarVariable name="der(state.span[1].w[21])" valueReference="201" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[21]">
      <Real unit="m/s" derivative="98"/>
    </ScalarVariable>
    <!-- 202 -->
    <ScalarVariable name="der(state.span[1].w[22])" valueReference="202" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[22]">
      <Real unit="m/s" derivative="99"/>
    </ScalarVariable>
    <!-- 203 -->
    <ScalarVariable name="der(state.span[1].w[23])" valueReference="203" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[23]">
      <Real unit="m/s" derivative="100"/>
    </ScalarVariable>
    <!-- 204 -->
    <ScalarVariable name="der(state.span[1].w[24])" valueReference="204" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[24]">
      <Real unit="m/s" derivative="101"/>
    </ScalarVariable>
    <!-- 205 -->
    <ScalarVariable name="der(state.span[1].w[25])" valueReference="205" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[25]">
      <Real unit="m/s" derivative="102"/>
    </ScalarVariable>
    <!-- 206 -->
    <ScalarVariable name="der(state.span[1].w[26])" valueReference="206" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[26]">
      <Real unit="m/s" derivative="103"/>
    </ScalarVariable>
    <!-- 207 -->
    <ScalarVariable name="der(state.span[1].w[27])" valueReference="207" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[27]">
      <Real unit="m/s" derivative="104"/>
    </ScalarVariable>
    <!-- 208 -->
    <ScalarVariable name="der(state.span[1].w[28])" valueReference="208" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[28]">
      <Real unit="m/s" derivative="105"/>
    </ScalarVariable>
    <!-- 209 -->
    <ScalarVariable name="der(state.span[1].w[29])" valueReference="209" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[29]">
      <Real unit="m/s" derivative="106"/>
    </ScalarVariable>
    <!-- 210 -->
    <ScalarVariable name="der(state.span[1].w[30])" valueReference="210" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[30]">
      <Real unit="m/s" derivative="107"/>
    </ScalarVariable>
    <!-- 211 -->
    <ScalarVariable name="der(state.span[1].w[31])" valueReference="211" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[31]">
      <Real unit="m/s" derivative="108"/>
    </ScalarVariable>
    <!-- 212 -->
    <ScalarVariable name="der(state.span[1].w[32])" valueReference="212" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[32]">
      <Real unit="m/s" derivative="109"/>
    </ScalarVariable>
    <!-- 213 -->
    <ScalarVariable name="der(state.span[1].w[33])" valueReference="213" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[33]">
      <Real unit="m/s" derivative="110"/>
    </ScalarVariable>
    <!-- 214 -->
    <ScalarVariable name="der(state.span[1].w[34])" valueReference="214" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[34]">
      <Real unit="m/s" derivative="111"/>
    </ScalarVariable>
    <!-- 215 -->
    <ScalarVariable name="der(state.span[1].w[35])" valueReference="215" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[35]">
      <Real unit="m/s" derivative="112"/>
    </ScalarVariable>
    <!-- 216 -->
    <ScalarVariable name="der(state.span[1].w[36])" valueReference="216" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[36]">
      <Real unit="m/s" derivative="113"/>
    </ScalarVariable>
    <!-- 217 -->
    <ScalarVariable name="der(state.span[1].w[37])" valueReference="217" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[37]">
      <Real unit="m/s" derivative="114"/>
    </ScalarVariable>
    <!-- 218 -->
    <ScalarVariable name="der(state.span[1].w[38])" valueReference="218" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[38]">
      <Real unit="m/s" derivative="115"/>
    </ScalarVariable>
    <!-- 219 -->
    <ScalarVariable name="der(state.span[1].w[39])" valueReference="219" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[39]">
      <Real unit="m/s" derivative="116"/>
    </ScalarVariable>
    <!-- 220 -->
    <ScalarVariable name="der(state.span[1].w[40])" valueReference="220" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[40]">
      <Real unit="m/s" derivative="117"/>
    </ScalarVariable>
    <!-- 221 -->
    <ScalarVariable name="der(state.span[1].w[41])" valueReference="221" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[41]">
      <Real unit="m/s" derivative="118"/>
    </ScalarVariable>
    <!-- 222 -->
    <ScalarVariable name="der(state.span[1].w[42])" valueReference="222" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[42]">
      <Real unit="m/s" derivative="119"/>
    </ScalarVariable>
    <!-- 223 -->
    <ScalarVariable name="der(state.span[1].w[43])" valueReference="223" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[43]">
      <Real unit="m/s" derivative="120"/>
    </ScalarVariable>
    <!-- 224 -->
    <ScalarVariable name="der(state.span[1].w[44])" valueReference="224" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[44]">
      <Real unit="m/s" derivative="121"/>
    </ScalarVariable>
    <!-- 225 -->
    <ScalarVariable name="der(state.span[1].w[45])" valueReference="225" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[45]">
      <Real unit="m/s" derivative="122"/>
    </ScalarVariable>
    <!-- 226 -->
    <ScalarVariable name="der(state.span[1].w[46])" valueReference="226" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[46]">
      <Real unit="m/s" derivative="123"/>
    </ScalarVariable>
    <!-- 227 -->
    <ScalarVariable name="der(state.span[1].w[47])" valueReference="227" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[47]">
      <Real unit="m/s" derivative="124"/>
    </ScalarVariable>
    <!-- 228 -->
    <ScalarVariable name="der(state.span[1].w[48])" valueReference="228" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[48]">
      <Real unit="m/s" derivative="125"/>
    </ScalarVariable>
    <!-- 229 -->
    <ScalarVariable name="der(state.span[1].w[49])" valueReference="229" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[49]">
      <Real unit="m/s" derivative="126"/>
    </ScalarVariable>
    <!-- 230 -->
    <ScalarVariable name="der(state.span[1].wdot[1])" valueReference="230" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[1]">
      <Real unit="m/s2" derivative="127"/>
    </ScalarVariable>
    <!-- 231 -->
    <ScalarVariable name="der(state.span[1].wdot[2])" valueReference="231" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[2]">
      <Real unit="m/s2" derivative="128"/>
    </ScalarVariable>
    <!-- 232 -->
    <ScalarVariable name="der(state.span[1].wdot[3])" valueReference="232" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[3]">
      <Real unit="m/s2" derivative="129"/>
    </ScalarVariable>
    <!-- 233 -->
    <ScalarVariable name="der(state.span[1].wdot[4])" valueReference="233" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[4]">
      <Real unit="m/s2" derivative="130"/>
    </ScalarVariable>
    <!-- 234 -->
    <ScalarVariable name="der(state.span[1].wdot[5])" valueReference="234" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[5]">
      <Real unit="m/s2" derivative="131"/>
    </ScalarVariable>
    <!-- 235 -->
    <ScalarVariable name="der(state.span[1].wdot[6])" valueReference="235" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[6]">
      <Real unit="m/s2" derivative="132"/>
    </ScalarVariable>
    <!-- 236 -->
    <ScalarVariable name="der(state.span[1].wdot[7])" valueReference="236" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[7]">
      <Real unit="m/s2" derivative="133"/>
    </ScalarVariable>
    <!-- 237 -->
    <ScalarVariable name="der(state.span[1].wdot[8])" valueReference="237" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[8]">
      <Real unit="m/s2" derivative="134"/>
    </ScalarVariable>
    <!-- 238 -->
    <ScalarVariable name="der(state.span[1].wdot[9])" valueReference="238" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[9]">
      <Real unit="m/s2" derivative="135"/>
    </ScalarVariable>
    <!-- 239 -->
    <ScalarVariable name="der(state.span[1].wdot[10])" valueReference="239" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[10]">
      <Real unit="m/s2" derivative="136"/>
    </ScalarVariable>
    <!-- 240 -->
    <ScalarVariable name="der(state.span[1].wdot[11])" valueReference="240" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[11]">
      <Real unit="m/s2" derivative="137"/>
    </ScalarVariable>
    <!-- 241 -->
    <ScalarVariable name="der(state.span[1].wdot[12])" valueReference="241" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[12]">
      <Real unit="m/s2" derivative="138"/>
    </ScalarVariable>
    <!-- 242 -->
    <ScalarVariable name="der(state.span[1].wdot[13])" valueReference="242" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[13]">
      <Real unit="m/s2" derivative="139"/>
    </ScalarVariable>
    <!-- 243 -->
    <ScalarVariable name="der(state.span[1].wdot[14])" valueReference="243" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[14]">
      <Real unit="m/s2" derivative="140"/>
    </ScalarVariable>
    <!-- 244 -->
    <ScalarVariable name="der(state.span[1].wdot[15])" valueReference="244" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[15]">
      <Real unit="m/s2" derivative="141"/>
    </ScalarVariable>
    <!-- 245 -->
    <ScalarVariable name="der(state.span[1].wdot[16])" valueReference="245" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[16]">
      <Real unit="m/s2" derivative="142"/>
    </ScalarVariable>
    <!-- 246 -->
    <ScalarVariable name="der(state.span[1].wdot[17])" valueReference="246" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[17]">
      <Real unit="m/s2" derivative="143"/>
    </ScalarVariable>
    <!-- 247 -->
    <ScalarVariable name="der(state.span[1].wdot[18])" valueReference="247" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[18]">
      <Real unit="m/s2" derivative="144"/>
    </ScalarVariable>
    <!-- 248 -->
    <ScalarVariable name="der(state.span[1].wdot[19])" valueReference="248" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[19]">
      <Real unit="m/s2" derivative="145"/>
    </ScalarVariable>
    <!-- 249 -->
    <ScalarVariable name="der(state.span[1].wdot[20])" valueReference="249" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[20]">
      <Real unit="m/s2" derivative="146"/>
    </ScalarVariable>
    <!-- 250 -->
    <ScalarVariable name="der(state.span[1].wdot[21])" valueReference="250" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[21]">
      <Real unit="m/s2" derivative="147"/>
    </ScalarVariable>
    <!-- 251 -->
    <ScalarVariable name="der(state.span[1].wdot[22])" valueReference="251" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[22]">
      <Real unit="m/s2" derivative="148"/>
    </ScalarVariable>
    <!-- 252 -->
    <ScalarVariable name="der(state.span[1].wdot[23])" valueReference="252" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[23]">
      <Real unit="m/s2" derivative="149"/>
    </ScalarVariable>
    <!-- 253 -->
    <ScalarVariable name="der(state.span[1].wdot[24])" valueReference="253" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[24]">
      <Real unit="m/s2" derivative="150"/>
    </ScalarVariable>
    <!-- 254 -->
    <ScalarVariable name="der(state.span[1].wdot[25])" valueReference="254" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[25]">
      <Real unit="m/s2" derivative="151"/>
    </ScalarVariable>
    <!-- 255 -->
    <ScalarVariable name="der(state.span[1].wdot[26])" valueReference="255" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[26]">
      <Real unit="m/s2" derivative="152"/>
    </ScalarVariable>
    <!-- 256 -->
    <ScalarVariable name="der(state.span[1].wdot[27])" valueReference="256" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[27]">
      <Real unit="m/s2" derivative="153"/>
    </ScalarVariable>
    <!-- 257 -->
    <ScalarVariable name="der(state.span[1].wdot[28])" valueReference="257" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[28]">
      <Real unit="m/s2" derivative="154"/>
    </ScalarVariable>
    <!-- 258 -->
    <ScalarVariable name="der(state.span[1].wdot[29])" valueReference="258" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[29]">
      <Real unit="m/s2" derivative="155"/>
    </ScalarVariable>
    <!-- 259 -->
    <ScalarVariable name="der(state.span[1].wdot[30])" valueReference="259" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[30]">
      <Real unit="m/s2" derivative="156"/>
    </ScalarVariable>
    <!-- 260 -->
    <ScalarVariable name="der(state.span[1].wdot[31])" valueReference="260" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[31]">
      <Real unit="m/s2" derivative="157"/>
    </ScalarVariable>
    <!-- 261 -->
    <ScalarVariable name="der(state.span[1].wdot[32])" valueReference="261" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[32]">
      <Real unit="m/s2" derivative="158"/>
    </ScalarVariable>
    <!-- 262 -->
    <ScalarVariable name="der(state.span[1].wdot[33])" valueReference="262" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[33]">
      <Real unit="m/s2" derivative="159"/>
    </ScalarVariable>
    <!-- 263 -->
    <ScalarVariable name="der(state.span[1].wdot[34])" valueReference="263" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[34]">
      <Real unit="m/s2" derivative="160"/>
    </ScalarVariable>
    <!-- 264 -->
    <ScalarVariable name="der(state.span[1].wdot[35])" valueReference="264" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[35]">
      <Real unit="m/s2" derivative="161"/>
    </ScalarVariable>
    <!-- 265 -->
    <ScalarVariable name="der(state.span[1].wdot[36])" valueReference="265" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[36]">
      <Real unit="m/s2" derivative="162"/>
    </ScalarVariable>
    <!-- 266 -->
    <ScalarVariable name="der(state.span[1].wdot[37])" valueReference="266" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[37]">
      <Real unit="m/s2" derivative="163"/>
    </ScalarVariable>
    <!-- 267 -->
    <ScalarVariable name="der(state.span[1].wdot[38])" valueReference="267" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[38]">
      <Real unit="m/s2" derivative="164"/>
    </ScalarVariable>
    <!-- 268 -->
    <ScalarVariable name="der(state.span[1].wdot[39])" valueReference="268" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[39]">
      <Real unit="m/s2" derivative="165"/>
    </ScalarVariable>
    <!-- 269 -->
    <ScalarVariable name="der(state.span[1].wdot[40])" valueReference="269" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[40]">
      <Real unit="m/s2" derivative="166"/>
    </ScalarVariable>
    <!-- 270 -->
    <ScalarVariable name="der(state.span[1].wdot[41])" valueReference="270" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[41]">
      <Real unit="m/s2" derivative="167"/>
    </ScalarVariable>
    <!-- 271 -->
    <ScalarVariable name="der(state.span[1].wdot[42])" valueReference="271" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[42]">
      <Real unit="m/s2" derivative="168"/>
    </ScalarVariable>
    <!-- 272 -->
    <ScalarVariable name="der(state.span[1].wdot[43])" valueReference="272" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[43]">
      <Real unit="m/s2" derivative="169"/>
    </ScalarVariable>
    <!-- 273 -->
    <ScalarVariable name="der(state.span[1].wdot[44])" valueReference="273" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[44]">
      <Real unit="m/s2" derivative="170"/>
    </ScalarVariable>
    <!-- 274 -->
    <ScalarVariable name="der(state.span[1].wdot[45])" valueReference="274" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[45]">
      <Real unit="m/s2" derivative="171"/>
    </ScalarVariable>
    <!-- 275 -->
    <ScalarVariable name="der(state.span[1].wdot[46])" valueReference="275" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[46]">
      <Real unit="m/s2" derivative="172"/>
    </ScalarVariable>
    <!-- 276 -->
    <ScalarVariable name="der(state.span[1].wdot[47])" valueReference="276" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[47]">
      <Real unit="m/s2" derivative="173"/>
    </ScalarVariable>
    <!-- 277 -->
    <ScalarVariable name="der(state.span[1].wdot[48])" valueReference="277" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[48]">
      <Real unit="m/s2" derivative="174"/>
    </ScalarVariable>
    <!-- 278 -->
    <ScalarVariable name="der(state.span[1].wdot[49])" valueReference="278" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[49]">
      <Real unit="m/s2" derivative="175"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="50" dependencies="73 74 75 76 77"/>
      <Unknown index="51" dependencies="47 73 74 75 76"/>
      <Unknown index="52" dependencies="47 73 74 75 76 77"/>
      <Unknown index="53" dependencies="46 89 90"/>
      <Unknown index="54" dependencies="102"/>
      <Unknown index="55" dependencies="114 115"/>
      <Unknown index="56" dependencies="46 102"/>
      <Unknown index="57" dependencies="46 73 75 102"/>
      <Unknown index="58" dependencies="46 47 48 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175"/>
      <Unknown index="59" dependencies="47 73 74 75 76 77"/>
      <Unknown index="60"/>
      <Unknown index="61" dependencies="47 73 74"/>
      <Unknown index="62" dependencies="73"/>
      <Unknown index="63" dependencies="73"/>
      <Unknown index="64" dependencies="73"/>
      <Unknown index="65" dependencies="47 73 74"/>
      <Unknown index="66" dependencies="44 47 49 73 74 75 76 77"/>
      <Unknown index="67" dependencies="47 75 76"/>
      <Unknown index="68" dependencies="75"/>
      <Unknown index="69" dependencies="75"/>
      <Unknown index="70" dependencies="75"/>
      <Unknown index="71" dependencies="47 75 76"/>
      <Unknown index="72" dependencies="45 47 49 73 74 75 76 77"/>
    </Outputs>
    <Derivatives>
      <Unknown index="176" dependencies="47 73 74"/>
      <Unknown index="177" dependencies="44 47 49 73 74 75 76 77"/>
      <Unknown index="178" dependencies="47 75 76"/>
      <Unknown index="179" dependencies="45 47 49 73 74 75 76 77"/>
      <Unknown index="180" dependencies="73 74 75 76 77"/>
      <Unknown index="181" dependencies="127"/>
      <Unknown index="182" dependencies="128"/>
      <Unknown index="183" dependencies="129"/>
      <Unknown index="184" dependencies="130"/>
      <Unknown index="185" dependencies="131"/>
      <Unknown index="186" dependencies="132"/>
      <Unknown index="187" dependencies="133"/>
      <Unknown index="188" dependencies="134"/>
      <Unknown index="189" dependencies="135"/>
      <Unknown index="190" dependencies="136"/>
      <Unknown index="191" dependencies="137"/>
      <Unknown index="192" dependencies="138"/>
      <Unknown index="193" dependencies="139"/>
      <Unknown index="194" dependencies="140"/>
      <Unknown index="195" dependencies="141"/>
      <Unknown index="196" dependencies="142"/>
      <Unknown index="197" dependencies="143"/>
      <Unknown index="198" dependencies="144"/>
      <Unknown index="199" dependencies="145"/>
      <Unknown index="200" dependencies="146"/>
      <Unknown index="201" dependencies="147"/>
      <Unknown index="202" dependencies="148"/>
      <Unknown index="203" dependencies="149"/>
      <Unknown index="204" dependencies="150"/>
      <Unknown index="205" dependencies="151"/>
      <Unknown index="206" dependencies="152"/>
      <Unknown index="207" dependencies="153"/>
      <Unknown index="208" dependencies="154"/>
      <Unknown index="209" dependencies="155"/>
      <Unknown index="210" dependencies="156"/>
      <Unknown index="211" dependencies="157"/>
      <Unknown index="212" dependencies="158"/>
      <Unknown index="213" dependencies="159"/>
      <Unknown index="214" dependencies="160"/>
      <Unknown index="215" dependencies="161"/>
      <Unknown index="216" dependencies="162"/>
      <Unknown index="217" dependencies="163"/>
      <Unknown index="218" dependencies="164"/>
      <Unknown index="219" dependencies="165"/>
      <Unknown index="220" dependencies="166"/>
      <Unknown index="221" dependencies="167"/>
      <Unknown index="222" dependencies="168"/>
      <Unknown index="223" dependencies="169"/>
      <Unknown index="224" dependencies="170"/>
      <Unknown index="225" dependencies="171"/>
      <Unknown index="226" dependencies="172"/>
      <Unknown index="227" dependencies="173"/>
      <Unknown index="228" dependencies="174"/>
      <Unknown index="229" dependencies="175"/>
      <Unknown index="230" dependencies="44 45 46 47 48 49 73 74 75 76 77 78 79 128"/>
      <Unknown index="231" dependencies="44 45 47 49 73 74 75 76 77 78 79 80 127 129"/>
      <Unknown index="232" dependencies="44 45 47 49 73 74 75 76 77 79 80 81 128 130"/>
      <Unknown index="233" dependencies="44 45 47 49 73 74 75 76 77 80 81 82 129 131"/>
      <Unknown index="234" dependencies="44 45 47 49 73 74 75 76 77 81 82 83 130 132"/>
      <Unknown index="235" dependencies="44 45 47 49 73 74 75 76 77 82 83 84 131 133"/>
      <Unknown index="236" dependencies="44 45 47 49 73 74 75 76 77 83 84 85 132 134"/>
      <Unknown index="237" dependencies="44 45 47 49 73 74 75 76 77 84 85 86 133 135"/>
      <Unknown index="238" dependencies="44 45 47 49 73 74 75 76 77 85 86 87 134 136"/>
      <Unknown index="239" dependencies="44 45 47 49 73 74 75 76 77 86 87 88 135 137"/>
      <Unknown index="240" dependencies="44 45 47 49 73 74 75 76 77 87 88 89 136 138"/>
      <Unknown index="241" dependencies="44 45 47 49 73 74 75 76 77 88 89 90 137 139"/>
      <Unknown index="242" dependencies="44 45 47 49 73 74 75 76 77 89 90 91 138 140"/>
      <Unknown index="243" dependencies="44 45 47 49 73 74 75 76 77 90 91 92 139 141"/>
      <Unknown index="244" dependencies="44 45 47 49 73 74 75 76 77 91 92 93 140 142"/>
      <Unknown index="245" dependencies="44 45 47 49 73 74 75 76 77 92 93 94 141 143"/>
      <Unknown index="246" dependencies="44 45 47 49 73 74 75 76 77 93 94 95 142 144"/>
      <Unknown index="247" dependencies="44 45 47 49 73 74 75 76 77 94 95 96 143 145"/>
      <Unknown index="248" dependencies="44 45 47 49 73 74 75 76 77 95 96 97 144 146"/>
      <Unknown index="249" dependencies="44 45 47 49 73 74 75 76 77 96 97 98 145 147"/>
      <Unknown index="250" dependencies="44 45 47 49 73 74 75 76 77 97 98 99 146 148"/>
      <Unknown index="251" dependencies="44 45 47 49 73 74 75 76 77 98 99 100 147 149"/>
      <Unknown index="252" dependencies="44 45 47 49 73 74 75 76 77 99 100 101 148 150"/>
      <Unknown index="253" dependencies="44 45 47 49 73 74 75 76 77 100 101 102 149 151"/>
      <Unknown index="254" dependencies="44 45 47 49 73 74 75 76 77 101 102 103 150 152"/>
      <Unknown index="255" dependencies="44 45 47 49 73 74 75 76 77 102 103 104 151 153"/>
      <Unknown index="256" dependencies="44 45 47 49 73 74 75 76 77 103 104 105 152 154"/>
      <Unknown index="257" dependencies="44 45 47 49 73 74 75 76 77 104 105 106 153 155"/>
      <Unknown index="258" dependencies="44 45 47 49 73 74 75 76 77 105 106 107 154 156"/>
      <Unknown index="259" dependencies="44 45 47 49 73 74 75 76 77 106 107 108 155 157"/>
      <Unknown index="260" dependencies="44 45 47 49 73 74 75 76 77 107 108 109 156 158"/>
      <Unknown index="261" dependencies="44 45 47 49 73 74 75 76 77 108 109 110 157 159"/>
      <Unknown index="262" dependencies="44 45 47 49 73 74 75 76 77 109 110 111 158 160"/>
      <Unknown index="263" dependencies="44 45 47 49 73 74 75 76 77 110 111 112 159 161"/>
      <Unknown index="264" dependencies="44 45 47 49 73 74 75 76 77 111 112 113 160 162"/>
      <Unknown index="265" dependencies="44 45 47 49 73 74 75 76 77 112 113 114 161 163"/>
      <Unknown index="266" dependencies="44 45 47 49 73 74 75 76 77 113 114 115 162 164"/>
      <Unknown index="267" dependencies="44 45 47 49 73 74 75 76 77 114 115 116 163 165"/>
      <Unknown index="268" dependencies="44 45 47 49 73 74 75 76 77 115 116 117 164 166"/>
      <Unknown index="269" dependencies="44 45 47 49 73 74 75 76 77 116 117 118 165 167"/>
      <Unknown index="270" dependencies="44 45 47 49 73 74 75 76 77 117 118 119 166 168"/>
      <Unknown index="271" dependencies="44 45 47 49 73 74 75 76 77 118 119 120 167 169"/>
      <Unknown index="272" dependencies="44 45 47 49 73 74 75 76 77 119 120 121 168 170"/>
      <Unknown index="273" dependencies="44 45 47 49 73 74 75 76 77 120 121 122 169 171"/>
      <Unknown index="274" dependencies="44 45 47 49 73 74 75 76 77 121 122 123 170 172"/>
      <Unknown index="275" dependencies="44 45 47 49 73 74 75 76 77 122 123 124 171 173"/>
      <Unknown index="276" dependencies="44 45 47 49 73 74 75 76 77 123 124 125 172 174"/>
      <Unknown index="277" dependencies="44 45 47 49 73 74 75 76 77 124 125 126 173 175"/>
      <Unknown index="278" dependencies="44 45 47 49 73 74 75 76 77 125 126 174"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
