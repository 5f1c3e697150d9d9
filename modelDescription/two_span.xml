<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="r2r_two_span" guid="{88bf6574-4597-d08b-4065-a48355835131}" description="Unwinder, one idler, rewinder: two spans (thesis chapter 4; idler R = 0.038 m from table 5.1 and L = 0.95 m assumed)" generationTool="r2r-web 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="6">
  <ModelExchange modelIdentifier="r2r_two_span" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="r2r_two_span" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <ScalarVariable name="idler.R0" valueReference="28" causality="parameter" variability="fixed" initial="exact" description="radius">
      <Real unit="m" min="0" start="0.038"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="idler.e" valueReference="29" causality="parameter" variability="fixed" initial="exact" description="eccentricity (out-of-roundness) of the roll">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="idler.C" valueReference="30" causality="parameter" variability="tunable" initial="exact" description="Coulomb friction torque">
      <Real unit="N.m" min="0" start="0.004"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="idler.b_v" valueReference="31" causality="parameter" variability="tunable" initial="exact" description="viscous friction coefficient">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="idler.J_roll" valueReference="32" causality="parameter" variability="fixed" initial="exact" description="moment of inertia">
      <Real unit="kg.m2" min="0" start="0.001"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="rewinder.R0" valueReference="33" causality="parameter" variability="fixed" initial="exact" description="initial radius">
      <Real unit="m" min="0" start="0.04"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="rewinder.e" valueReference="34" causality="parameter" variability="fixed" initial="exact" description="eccentricity (out-of-roundness) of the roll">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="rewinder.C" valueReference="35" causality="parameter" variability="tunable" initial="exact" description="Coulomb friction torque">
      <Real unit="N.m" min="0" start="0.004"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="rewinder.b_v" valueReference="36" causality="parameter" variability="tunable" initial="exact" description="viscous friction coefficient">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="rewinder.Rc" valueReference="37" causality="parameter" variability="fixed" initial="exact" description="core radius">
      <Real unit="m" min="0" start="0.04"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="rewinder.rho_r" valueReference="38" causality="parameter" variability="fixed" initial="exact" description="core density">
      <Real unit="kg/m3" min="0" start="8050"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="rewinder.W" valueReference="39" causality="parameter" variability="fixed" initial="exact" description="roll width">
      <Real unit="m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="span[1].L" valueReference="40" causality="parameter" variability="fixed" initial="exact" description="free length of the span">
      <Real unit="m" min="0" start="0.95"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="span[1].a0" valueReference="41" causality="parameter" variability="fixed" initial="exact" description="initial displacement amplitude a0*sin(a0_mode*pi*x/L)">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="span[1].a0_mode" valueReference="42" causality="parameter" variability="fixed" initial="exact" description="mode number of the initial displacement">
      <Integer min="1" start="1"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="span[1].b0" valueReference="43" causality="parameter" variability="fixed" initial="exact" description="initial velocity amplitude b0*exp(x/L)*sin(pi*x/L)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="span[1].g_v" valueReference="44" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the transport speed (downstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="span[1].g_c" valueReference="45" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the wave speed (downstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="span[1].g_v_up" valueReference="46" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the transport speed (upstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="span[1].g_c_up" valueReference="47" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the wave speed (upstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="span[1].x_probe" valueReference="48" causality="parameter" variability="tunable" initial="exact" description="position of the movable displacement sensor, fraction of L">
      <Real unit="1" min="0" max="1" start="0.5"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="span[2].L" valueReference="49" causality="parameter" variability="fixed" initial="exact" description="free length of the span">
      <Real unit="m" min="0" start="0.95"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="span[2].a0" valueReference="50" causality="parameter" variability="fixed" initial="exact" description="initial displacement amplitude a0*sin(a0_mode*pi*x/L)">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="span[2].a0_mode" valueReference="51" causality="parameter" variability="fixed" initial="exact" description="mode number of the initial displacement">
      <Integer min="1" start="1"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="span[2].b0" valueReference="52" causality="parameter" variability="fixed" initial="exact" description="initial velocity amplitude b0*exp(x/L)*sin(pi*x/L)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="span[2].g_v" valueReference="53" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the transport speed (downstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="span[2].g_c" valueReference="54" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the wave speed (downstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="span[2].g_v_up" valueReference="55" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the transport speed (upstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="span[2].g_c_up" valueReference="56" causality="parameter" variability="fixed" initial="exact" description="boundary-control gain on the wave speed (upstream end)">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="span[2].x_probe" valueReference="57" causality="parameter" variability="tunable" initial="exact" description="position of the movable displacement sensor, fraction of L">
      <Real unit="1" min="0" max="1" start="0.5"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="unwinder.tau" valueReference="58" causality="input" variability="continuous" description="motor torque (control_mode = 0; ignored with control_mode = 1)">
      <Real unit="N.m" start="-4.5"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="rewinder.tau" valueReference="59" causality="input" variability="continuous" description="motor torque (control_mode = 0; ignored with control_mode = 1)">
      <Real unit="N.m" start="1.2"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="span[1].disturbance" valueReference="60" causality="input" variability="continuous" description="transverse displacement imposed at the span&apos;s upstream end">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="span[2].disturbance" valueReference="61" causality="input" variability="continuous" description="transverse displacement imposed at the span&apos;s upstream end">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="v_ref" valueReference="62" causality="input" variability="continuous" description="speed set-point (control_mode = 1) or prescribed speed (r2r_coupled = false)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="span[1].disturbance_rate" valueReference="63" causality="input" variability="continuous" description="rate of the disturbance, added to its input derivative (for Model Exchange, which has none)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="span[2].disturbance_rate" valueReference="64" causality="input" variability="continuous" description="rate of the disturbance, added to its input derivative (for Model Exchange, which has none)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="v_ref_rate" valueReference="65" causality="input" variability="continuous" description="rate of v_ref, added to its input derivative (for Model Exchange, which has none): the speed law&apos;s feed-forward and the prescribed acceleration">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="span[1].T" valueReference="66" causality="output" variability="continuous" initial="calculated" description="transmitted tension">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="span[1].v" valueReference="67" causality="output" variability="continuous" initial="calculated" description="transport speed">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="span[1].v_star" valueReference="68" causality="output" variability="continuous" initial="calculated" description="dimensionless speed abs(v)/max(c, 1e-9 m/s); &gt;= 1 is supercritical">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="span[1].w_25" valueReference="69" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.25 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="span[1].w_50" valueReference="70" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.5 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="span[1].w_75" valueReference="71" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.75 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="span[1].w_probe" valueReference="72" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = x_probe*L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="span[1].w_50_rel" valueReference="73" causality="output" variability="continuous" initial="calculated" description="mid-span displacement relative to the chord between the contact points">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="span[1].E" valueReference="74" causality="output" variability="continuous" initial="calculated" description="vibration energy of the span">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="span[1].f1" valueReference="75" causality="output" variability="continuous" initial="calculated" description="first natural frequency at the current v, T (0 when slack or supercritical)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="span[1].slack" valueReference="76" causality="output" variability="discrete" initial="calculated" description="true while the span carries no tension">
      <Boolean/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="span[2].T" valueReference="77" causality="output" variability="continuous" initial="calculated" description="transmitted tension">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="span[2].v" valueReference="78" causality="output" variability="continuous" initial="calculated" description="transport speed">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="span[2].v_star" valueReference="79" causality="output" variability="continuous" initial="calculated" description="dimensionless speed abs(v)/max(c, 1e-9 m/s); &gt;= 1 is supercritical">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="span[2].w_25" valueReference="80" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.25 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="span[2].w_50" valueReference="81" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.5 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="span[2].w_75" valueReference="82" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = 0.75 L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="span[2].w_probe" valueReference="83" causality="output" variability="continuous" initial="calculated" description="transverse displacement at x = x_probe*L">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="span[2].w_50_rel" valueReference="84" causality="output" variability="continuous" initial="calculated" description="mid-span displacement relative to the chord between the contact points">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="span[2].E" valueReference="85" causality="output" variability="continuous" initial="calculated" description="vibration energy of the span">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="span[2].f1" valueReference="86" causality="output" variability="continuous" initial="calculated" description="first natural frequency at the current v, T (0 when slack or supercritical)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="span[2].slack" valueReference="87" causality="output" variability="discrete" initial="calculated" description="true while the span carries no tension">
      <Boolean/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="unwinder.omega" valueReference="88" causality="output" variability="continuous" initial="calculated" description="angular speed">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="unwinder.theta" valueReference="89" causality="output" variability="continuous" initial="calculated" description="angle turned since the start">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="unwinder.R" valueReference="90" causality="output" variability="continuous" initial="calculated" description="radius">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="unwinder.J" valueReference="91" causality="output" variability="continuous" initial="calculated" description="moment of inertia">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="unwinder.V" valueReference="92" causality="output" variability="continuous" initial="calculated" description="surface speed R*omega">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="unwinder.tau_motor" valueReference="93" causality="output" variability="continuous" initial="calculated" description="motor torque actually applied">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="idler.omega" valueReference="94" causality="output" variability="continuous" initial="calculated" description="angular speed">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="idler.theta" valueReference="95" causality="output" variability="continuous" initial="calculated" description="angle turned since the start">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="idler.R" valueReference="96" causality="output" variability="continuous" initial="calculated" description="radius">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="idler.J" valueReference="97" causality="output" variability="continuous" initial="calculated" description="moment of inertia">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="idler.V" valueReference="98" causality="output" variability="continuous" initial="calculated" description="surface speed R*omega">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="rewinder.omega" valueReference="99" causality="output" variability="continuous" initial="calculated" description="angular speed">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="rewinder.theta" valueReference="100" causality="output" variability="continuous" initial="calculated" description="angle turned since the start">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="rewinder.R" valueReference="101" causality="output" variability="continuous" initial="calculated" description="radius">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="rewinder.J" valueReference="102" causality="output" variability="continuous" initial="calculated" description="moment of inertia">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="rewinder.V" valueReference="103" causality="output" variability="continuous" initial="calculated" description="surface speed R*omega">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="rewinder.tau_motor" valueReference="104" causality="output" variability="continuous" initial="calculated" description="motor torque actually applied">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="state.unwinder.theta" valueReference="105" causality="local" variability="continuous" initial="calculated" description="angle of roll unwinder (MODEL.md §4)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="state.unwinder.Omega" valueReference="106" causality="local" variability="continuous" initial="calculated" description="angular speed of roll unwinder (MODEL.md §4)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="state.idler.theta" valueReference="107" causality="local" variability="continuous" initial="calculated" description="angle of roll idler (MODEL.md §4)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="state.idler.Omega" valueReference="108" causality="local" variability="continuous" initial="calculated" description="angular speed of roll idler (MODEL.md §4)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="state.rewinder.theta" valueReference="109" causality="local" variability="continuous" initial="calculated" description="angle of roll rewinder (MODEL.md §4)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="state.rewinder.Omega" valueReference="110" causality="local" variability="continuous" initial="calculated" description="angular speed of roll rewinder (MODEL.md §4)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="state.span[1].T_elastic" valueReference="111" causality="local" variability="continuous" initial="calculated" description="elastic tension of span[1] (MODEL.md §4)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="state.span[2].T_elastic" valueReference="112" causality="local" variability="continuous" initial="calculated" description="elastic tension of span[2] (MODEL.md §4)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="state.span[1].w[1]" valueReference="113" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 1">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="state.span[1].w[2]" valueReference="114" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 2">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="state.span[1].w[3]" valueReference="115" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 3">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="state.span[1].w[4]" valueReference="116" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 4">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="state.span[1].w[5]" valueReference="117" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 5">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="state.span[1].w[6]" valueReference="118" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 6">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="state.span[1].w[7]" valueReference="119" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 7">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="state.span[1].w[8]" valueReference="120" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 8">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="state.span[1].w[9]" valueReference="121" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 9">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="state.span[1].w[10]" valueReference="122" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 10">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="state.span[1].w[11]" valueReference="123" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 11">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="state.span[1].w[12]" valueReference="124" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 12">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="state.span[1].w[13]" valueReference="125" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 13">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="state.span[1].w[14]" valueReference="126" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 14">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="state.span[1].w[15]" valueReference="127" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 15">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="state.span[1].w[16]" valueReference="128" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 16">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="state.span[1].w[17]" valueReference="129" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 17">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="state.span[1].w[18]" valueReference="130" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 18">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="state.span[1].w[19]" valueReference="131" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 19">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="state.span[1].w[20]" valueReference="132" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 20">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="state.span[1].w[21]" valueReference="133" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 21">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="state.span[1].w[22]" valueReference="134" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 22">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="state.span[1].w[23]" valueReference="135" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 23">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="state.span[1].w[24]" valueReference="136" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 24">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="state.span[1].w[25]" valueReference="137" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 25">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="state.span[1].w[26]" valueReference="138" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 26">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="state.span[1].w[27]" valueReference="139" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 27">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="state.span[1].w[28]" valueReference="140" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 28">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="state.span[1].w[29]" valueReference="141" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 29">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="state.span[1].w[30]" valueReference="142" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 30">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="state.span[1].w[31]" valueReference="143" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 31">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="state.span[1].w[32]" valueReference="144" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 32">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="state.span[1].w[33]" valueReference="145" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 33">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="state.span[1].w[34]" valueReference="146" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 34">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="state.span[1].w[35]" valueReference="147" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 35">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="state.span[1].w[36]" valueReference="148" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 36">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="state.span[1].w[37]" valueReference="149" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 37">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="state.span[1].w[38]" valueReference="150" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 38">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="state.span[1].w[39]" valueReference="151" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 39">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="state.span[1].w[40]" valueReference="152" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 40">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="state.span[1].w[41]" valueReference="153" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 41">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="state.span[1].w[42]" valueReference="154" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 42">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="state.span[1].w[43]" valueReference="155" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 43">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="state.span[1].w[44]" valueReference="156" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 44">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="state.span[1].w[45]" valueReference="157" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 45">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="state.span[1].w[46]" valueReference="158" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 46">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="state.span[1].w[47]" valueReference="159" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 47">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="state.span[1].w[48]" valueReference="160" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 48">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="state.span[1].w[49]" valueReference="161" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[1] at grid node 49">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="state.span[1].wdot[1]" valueReference="162" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 1">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="state.span[1].wdot[2]" valueReference="163" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 2">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="state.span[1].wdot[3]" valueReference="164" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 3">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="state.span[1].wdot[4]" valueReference="165" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 4">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="state.span[1].wdot[5]" valueReference="166" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 5">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="state.span[1].wdot[6]" valueReference="167" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 6">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="state.span[1].wdot[7]" valueReference="168" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 7">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="state.span[1].wdot[8]" valueReference="169" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 8">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="state.span[1].wdot[9]" valueReference="170" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 9">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="state.span[1].wdot[10]" valueReference="171" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 10">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="state.span[1].wdot[11]" valueReference="172" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 11">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="state.span[1].wdot[12]" valueReference="173" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 12">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="state.span[1].wdot[13]" valueReference="174" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 13">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="state.span[1].wdot[14]" valueReference="175" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 14">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="state.span[1].wdot[15]" valueReference="176" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 15">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="state.span[1].wdot[16]" valueReference="177" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 16">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="state.span[1].wdot[17]" valueReference="178" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 17">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="state.span[1].wdot[18]" valueReference="179" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 18">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="state.span[1].wdot[19]" valueReference="180" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 19">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="state.span[1].wdot[20]" valueReference="181" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 20">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="state.span[1].wdot[21]" valueReference="182" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 21">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="state.span[1].wdot[22]" valueReference="183" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 22">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="state.span[1].wdot[23]" valueReference="184" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 23">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="state.span[1].wdot[24]" valueReference="185" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 24">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="state.span[1].wdot[25]" valueReference="186" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 25">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="state.span[1].wdot[26]" valueReference="187" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 26">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="state.span[1].wdot[27]" valueReference="188" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 27">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="state.span[1].wdot[28]" valueReference="189" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 28">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="state.span[1].wdot[29]" valueReference="190" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 29">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="state.span[1].wdot[30]" valueReference="191" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 30">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="state.span[1].wdot[31]" valueReference="192" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 31">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="state.span[1].wdot[32]" valueReference="193" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 32">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="state.span[1].wdot[33]" valueReference="194" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 33">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="state.span[1].wdot[34]" valueReference="195" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 34">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="state.span[1].wdot[35]" valueReference="196" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 35">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="state.span[1].wdot[36]" valueReference="197" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 36">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="state.span[1].wdot[37]" valueReference="198" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 37">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 199 -->
    <ScalarVariable name="state.span[1].wdot[38]" valueReference="199" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 38">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 200 -->
    <ScalarVariable name="state.span[1].wdot[39]" valueReference="200" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 39">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 201 -->
    <ScalarVariable name="state.span[1].wdot[40]" valueReference="201" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 40">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 202 -->
    <ScalarVariable name="state.span[1].wdot[41]" valueReference="202" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 41">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 203 -->
    <ScalarVariable name="state.span[1].wdot[42]" valueReference="203" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 42">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 204 -->
    <ScalarVariable name="state.span[1].wdot[43]" valueReference="204" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 43">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 205 -->
    <ScalarVariable name="state.span[1].wdot[44]" valueReference="205" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 44">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 206 -->
    <ScalarVariable name="state.span[1].wdot[45]" valueReference="206" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 45">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 207 -->
    <ScalarVariable name="state.span[1].wdot[46]" valueReference="207" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 46">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 208 -->
    <ScalarVariable name="state.span[1].wdot[47]" valueReference="208" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 47">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 209 -->
    <ScalarVariable name="state.span[1].wdot[48]" valueReference="209" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 48">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 210 -->
    <ScalarVariable name="state.span[1].wdot[49]" valueReference="210" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[1] at grid node 49">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 211 -->
    <ScalarVariable name="state.span[2].w[1]" valueReference="211" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 1">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 212 -->
    <ScalarVariable name="state.span[2].w[2]" valueReference="212" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 2">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 213 -->
    <ScalarVariable name="state.span[2].w[3]" valueReference="213" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 3">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 214 -->
    <ScalarVariable name="state.span[2].w[4]" valueReference="214" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 4">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 215 -->
    <ScalarVariable name="state.span[2].w[5]" valueReference="215" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 5">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 216 -->
    <ScalarVariable name="state.span[2].w[6]" valueReference="216" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 6">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 217 -->
    <ScalarVariable name="state.span[2].w[7]" valueReference="217" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 7">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 218 -->
    <ScalarVariable name="state.span[2].w[8]" valueReference="218" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 8">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 219 -->
    <ScalarVariable name="state.span[2].w[9]" valueReference="219" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 9">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 220 -->
    <ScalarVariable name="state.span[2].w[10]" valueReference="220" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 10">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 221 -->
    <ScalarVariable name="state.span[2].w[11]" valueReference="221" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 11">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 222 -->
    <ScalarVariable name="state.span[2].w[12]" valueReference="222" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 12">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 223 -->
    <ScalarVariable name="state.span[2].w[13]" valueReference="223" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 13">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 224 -->
    <ScalarVariable name="state.span[2].w[14]" valueReference="224" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 14">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 225 -->
    <ScalarVariable name="state.span[2].w[15]" valueReference="225" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 15">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 226 -->
    <ScalarVariable name="state.span[2].w[16]" valueReference="226" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 16">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 227 -->
    <ScalarVariable name="state.span[2].w[17]" valueReference="227" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 17">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 228 -->
    <ScalarVariable name="state.span[2].w[18]" valueReference="228" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 18">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 229 -->
    <ScalarVariable name="state.span[2].w[19]" valueReference="229" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 19">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 230 -->
    <ScalarVariable name="state.span[2].w[20]" valueReference="230" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 20">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 231 -->
    <ScalarVariable name="state.span[2].w[21]" valueReference="231" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 21">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 232 -->
    <ScalarVariable name="state.span[2].w[22]" valueReference="232" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 22">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 233 -->
    <ScalarVariable name="state.span[2].w[23]" valueReference="233" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 23">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 234 -->
    <ScalarVariable name="state.span[2].w[24]" valueReference="234" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 24">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 235 -->
    <ScalarVariable name="state.span[2].w[25]" valueReference="235" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 25">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 236 -->
    <ScalarVariable name="state.span[2].w[26]" valueReference="236" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 26">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 237 -->
    <ScalarVariable name="state.span[2].w[27]" valueReference="237" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 27">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 238 -->
    <ScalarVariable name="state.span[2].w[28]" valueReference="238" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 28">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 239 -->
    <ScalarVariable name="state.span[2].w[29]" valueReference="239" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 29">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 240 -->
    <ScalarVariable name="state.span[2].w[30]" valueReference="240" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 30">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 241 -->
    <ScalarVariable name="state.span[2].w[31]" valueReference="241" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 31">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 242 -->
    <ScalarVariable name="state.span[2].w[32]" valueReference="242" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 32">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 243 -->
    <ScalarVariable name="state.span[2].w[33]" valueReference="243" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 33">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 244 -->
    <ScalarVariable name="state.span[2].w[34]" valueReference="244" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 34">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 245 -->
    <ScalarVariable name="state.span[2].w[35]" valueReference="245" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 35">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 246 -->
    <ScalarVariable name="state.span[2].w[36]" valueReference="246" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 36">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 247 -->
    <ScalarVariable name="state.span[2].w[37]" valueReference="247" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 37">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 248 -->
    <ScalarVariable name="state.span[2].w[38]" valueReference="248" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 38">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 249 -->
    <ScalarVariable name="state.span[2].w[39]" valueReference="249" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 39">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 250 -->
    <ScalarVariable name="state.span[2].w[40]" valueReference="250" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 40">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 251 -->
    <ScalarVariable name="state.span[2].w[41]" valueReference="251" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 41">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 252 -->
    <ScalarVariable name="state.span[2].w[42]" valueReference="252" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 42">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 253 -->
    <ScalarVariable name="state.span[2].w[43]" valueReference="253" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 43">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 254 -->
    <ScalarVariable name="state.span[2].w[44]" valueReference="254" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 44">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 255 -->
    <ScalarVariable name="state.span[2].w[45]" valueReference="255" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 45">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 256 -->
    <ScalarVariable name="state.span[2].w[46]" valueReference="256" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 46">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 257 -->
    <ScalarVariable name="state.span[2].w[47]" valueReference="257" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 47">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 258 -->
    <ScalarVariable name="state.span[2].w[48]" valueReference="258" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 48">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 259 -->
    <ScalarVariable name="state.span[2].w[49]" valueReference="259" causality="local" variability="continuous" initial="calculated" description="transverse displacement of span[2] at grid node 49">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 260 -->
    <ScalarVariable name="state.span[2].wdot[1]" valueReference="260" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 1">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 261 -->
    <ScalarVariable name="state.span[2].wdot[2]" valueReference="261" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 2">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 262 -->
    <ScalarVariable name="state.span[2].wdot[3]" valueReference="262" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 3">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 263 -->
    <ScalarVariable name="state.span[2].wdot[4]" valueReference="263" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 4">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 264 -->
    <ScalarVariable name="state.span[2].wdot[5]" valueReference="264" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 5">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 265 -->
    <ScalarVariable name="state.span[2].wdot[6]" valueReference="265" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 6">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 266 -->
    <ScalarVariable name="state.span[2].wdot[7]" valueReference="266" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 7">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 267 -->
    <ScalarVariable name="state.span[2].wdot[8]" valueReference="267" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 8">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 268 -->
    <ScalarVariable name="state.span[2].wdot[9]" valueReference="268" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 9">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 269 -->
    <ScalarVariable name="state.span[2].wdot[10]" valueReference="269" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 10">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 270 -->
    <ScalarVariable name="state.span[2].wdot[11]" valueReference="270" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 11">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 271 -->
    <ScalarVariable name="state.span[2].wdot[12]" valueReference="271" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 12">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 272 -->
    <ScalarVariable name="state.span[2].wdot[13]" valueReference="272" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 13">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 273 -->
    <ScalarVariable name="state.span[2].wdot[14]" valueReference="273" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 14">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 274 -->
    <ScalarVariable name="state.span[2].wdot[15]" valueReference="274" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 15">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 275 -->
    <ScalarVariable name="state.span[2].wdot[16]" valueReference="275" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 16">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 276 -->
    <ScalarVariable name="state.span[2].wdot[17]" valueReference="276" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 17">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 277 -->
    <ScalarVariable name="state.span[2].wdot[18]" valueReference="277" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 18">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 278 -->
    <ScalarVariable name="state.span[2].wdot[19]" valueReference="278" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 19">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 279 -->
    <ScalarVariable name="state.span[2].wdot[20]" valueReference="279" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 20">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 280 -->
    <ScalarVariable name="state.span[2].wdot[21]" valueReference="280" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 21">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 281 -->
    <ScalarVariable name="state.span[2].wdot[22]" valueReference="281" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 22">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 282 -->
    <ScalarVariable name="state.span[2].wdot[23]" valueReference="282" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 23">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 283 -->
    <ScalarVariable name="state.span[2].wdot[24]" valueReference="283" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 24">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 284 -->
    <ScalarVariable name="state.span[2].wdot[25]" valueReference="284" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 25">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 285 -->
    <ScalarVariable name="state.span[2].wdot[26]" valueReference="285" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 26">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 286 -->
    <ScalarVariable name="state.span[2].wdot[27]" valueReference="286" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 27">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 287 -->
    <ScalarVariable name="state.span[2].wdot[28]" valueReference="287" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 28">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 288 -->
    <ScalarVariable name="state.span[2].wdot[29]" valueReference="288" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 29">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 289 -->
    <ScalarVariable name="state.span[2].wdot[30]" valueReference="289" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 30">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 290 -->
    <ScalarVariable name="state.span[2].wdot[31]" valueReference="290" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 31">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 291 -->
    <ScalarVariable name="state.span[2].wdot[32]" valueReference="291" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 32">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 292 -->
    <ScalarVariable name="state.span[2].wdot[33]" valueReference="292" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 33">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 293 -->
    <ScalarVariable name="state.span[2].wdot[34]" valueReference="293" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 34">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 294 -->
    <ScalarVariable name="state.span[2].wdot[35]" valueReference="294" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 35">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 295 -->
    <ScalarVariable name="state.span[2].wdot[36]" valueReference="295" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 36">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 296 -->
    <ScalarVariable name="state.span[2].wdot[37]" valueReference="296" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 37">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 297 -->
    <ScalarVariable name="state.span[2].wdot[38]" valueReference="297" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 38">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 298 -->
    <ScalarVariable name="state.span[2].wdot[39]" valueReference="298" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 39">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 299 -->
    <ScalarVariable name="state.span[2].wdot[40]" valueReference="299" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 40">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 300 -->
    <ScalarVariable name="state.span[2].wdot[41]" valueReference="300" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 41">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 301 -->
    <ScalarVariable name="state.span[2].wdot[42]" valueReference="301" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 42">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 302 -->
    <ScalarVariable name="state.span[2].wdot[43]" valueReference="302" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 43">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 303 -->
    <ScalarVariable name="state.span[2].wdot[44]" valueReference="303" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 44">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 304 -->
    <ScalarVariable name="state.span[2].wdot[45]" valueReference="304" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 45">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 305 -->
    <ScalarVariable name="state.span[2].wdot[46]" valueReference="305" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 46">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 306 -->
    <ScalarVariable name="state.span[2].wdot[47]" valueReference="306" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 47">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 307 -->
    <ScalarVariable name="state.span[2].wdot[48]" valueReference="307" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 48">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 308 -->
    <ScalarVariable name="state.span[2].wdot[49]" valueReference="308" causality="local" variability="continuous" initial="calculated" description="transverse velocity of span[2] at grid node 49">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 309 -->
    <ScalarVariable name="der(state.unwinder.theta)" valueReference="309" causality="local" variability="continuous" initial="calculated" description="time derivative of state.unwinder.theta">
      <Real unit="rad/s" derivative="105"/>
    </ScalarVariable>
    <!-- 310 -->
    <ScalarVariable name="der(state.unwinder.Omega)" valueReference="310" causality="local" variability="continuous" initial="calculated" description="time derivative of state.unwinder.Omega">
      <Real unit="rad/s2" derivative="106"/>
    </ScalarVariable>
    <!-- 311 -->
    <ScalarVariable name="der(state.idler.theta)" valueReference="311" causality="local" variability="continuous" initial="calculated" description="time derivative of state.idler.theta">
      <Real unit="rad/s" derivative="107"/>
    </ScalarVariable>
    <!-- 312 -->
    <ScalarVariable name="der(state.idler.Omega)" valueReference="312" causality="local" variability="continuous" initial="calculated" description="time derivative of state.idler.Omega">
      <Real unit="rad/s2" derivative="108"/>
    </ScalarVariable>
    <!-- 313 -->
    <ScalarVariable name="der(state.rewinder.theta)" valueReference="313" causality="local" variability="continuous" initial="calculated" description="time derivative of state.rewinder.theta">
      <Real unit="rad/s" derivative="109"/>
    </ScalarVariable>
    <!-- 314 -->
    <ScalarVariable name="der(state.rewinder.Omega)" valueReference="314" causality="local" variability="continuous" initial="calculated" description="time derivative of state.rewinder.Omega">
      <Real unit="rad/s2" derivative="110"/>
    </ScalarVariable>
    <!-- 315 -->
    <ScalarVariable name="der(state.span[1].T_elastic)" valueReference="315" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].T_elastic">
      <Real unit="N/s" derivative="111"/>
    </ScalarVariable>
    <!-- 316 -->
    <ScalarVariable name="der(state.span[2].T_elastic)" valueReference="316" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].T_elastic">
      <Real unit="N/s" derivative="112"/>
    </ScalarVariable>
    <!-- 317 -->
    <ScalarVariable name="der(state.span[1].w[1])" valueReference="317" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[1]">
      <Real unit="m/s" derivative="113"/>
    </ScalarVariable>
    <!-- 318 -->
    <ScalarVariable name="der(state.span[1].w[2])" valueReference="318" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[2]">
      <Real unit="m/s" derivative="114"/>
    </ScalarVariable>
    <!-- 319 -->
    <ScalarVariable name="der(state.span[1].w[3])" valueReference="319" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[3]">
      <Real unit="m/s" derivative="115"/>
    </ScalarVariable>
    <!-- 320 -->
    <ScalarVariable name="der(state.span[1].w[4])" valueReference="320" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[4]">
      <Real unit="m/s" derivative="116"/>
    </ScalarVariable>
    <!-- 321 -->
    <ScalarVariable name="der(state.span[1].w[5])" valueReference="321" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[5]">
      <Real unit="m/s" derivative="117"/>
    </ScalarVariable>
    <!-- 322 -->
    <ScalarVariable name="der(state.span[1].w[6])" valueReference="322" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[6]">
      <Real unit="m/s" derivative="118"/>
    </ScalarVariable>
    <!-- 323 -->
    <ScalarVariable name="der(state.span[1].w[7])" valueReference="323" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[7]">
      <Real unit="m/s" derivative="119"/>
    </ScalarVariable>
    <!-- 324 -->
    <ScalarVariable name="der(state.span[1].w[8])" valueReference="324" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[8]">
      <Real unit="m/s" derivative="120"/>
    </ScalarVariable>
    <!-- 325 -->
    <ScalarVariable name="der(state.span[1].w[9])" valueReference="325" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[9]">
      <Real unit="m/s" derivative="121"/>
    </ScalarVariable>
    <!-- 326 -->
    <ScalarVariable name="der(state.span[1].w[10])" valueReference="326" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[10]">
      <Real unit="m/s" derivative="122"/>
    </ScalarVariable>
    <!-- 327 -->
    <ScalarVariable name="der(state.span[1].w[11])" valueReference="327" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[11]">
      <Real unit="m/s" derivative="123"/>
    </ScalarVariable>
    <!-- 328 -->
    <ScalarVariable name="der(state.span[1].w[12])" valueReference="328" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[12]">
      <Real unit="m/s" derivative="124"/>
    </ScalarVariable>
    <!-- 329 -->
    <ScalarVariable name="der(state.span[1].w[13])" valueReference="329" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[13]">
      <Real unit="m/s" derivative="125"/>
    </ScalarVariable>
    <!-- 330 -->
    <ScalarVariable name="der(state.span[1].w[14])" valueReference="330" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[14]">
      <Real unit="m/s" derivative="126"/>
    </ScalarVariable>
    <!-- 331 -->
    <ScalarVariable name="der(state.span[1].w[15])" valueReference="331" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[15]">
      <Real unit="m/s" derivative="127"/>
    </ScalarVariable>
    <!-- 332 -->
    <ScalarVariable name="der(state.span[1].w[16])" valueReference="332" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[16]">
      <Real unit="m/s" derivative="128"/>
    </ScalarVariable>
    <!-- 333 -->
    <ScalarVariable name="der(state.span[1].w[17])" valueReference="333" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[17]">
      <Real unit="m/s" derivative="129"/>
    </ScalarVariable>
    <!-- 334 -->
    <ScalarVariable name="der(state.span[1].w[18])" valueReference="334" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[18]">
      <Real unit="m/s" derivative="130"/>
    </ScalarVariable>
    <!-- 335 -->
    <ScalarVariable name="der(state.span[1].w[19])" valueReference="335" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[19]">
      <Real unit="m/s" derivative="131"/>
    </ScalarVariable>
    <!-- 336 -->
    <ScalarVariable name="der(state.span[1].w[20])" valueReference="336" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[20]">
      <Real unit="m/s" derivative="132"/>
    </ScalarVariable>
    <!-- 337 -->
    <ScalarVariable name="der(state.span[1].w[21])" valueReference="337" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[21]">
      <Real unit="m/s" derivative="133"/>
    </ScalarVariable>
    <!-- 338 -->
    <ScalarVariable name="der(state.span[1].w[22])" valueReference="338" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[22]">
      <Real unit="m/s" derivative="134"/>
    </ScalarVariable>
    <!-- 339 -->
    <ScalarVariable name="der(state.span[1].w[23])" valueReference="339" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[23]">
      <Real unit="m/s" derivative="135"/>
    </ScalarVariable>
    <!-- 340 -->
    <ScalarVariable name="der(state.span[1].w[24])" valueReference="340" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[24]">
      <Real unit="m/s" derivative="136"/>
    </ScalarVariable>
    <!-- 341 -->
    <ScalarVariable name="der(state.span[1].w[25])" valueReference="341" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[25]">
      <Real unit="m/s" derivative="137"/>
    </ScalarVariable>
    <!-- 342 -->
    <ScalarVariable name="der(state.span[1].w[26])" valueReference="342" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[26]">
      <Real unit="m/s" derivative="138"/>
    </ScalarVariable>
    <!-- 343 -->
    <ScalarVariable name="der(state.span[1].w[27])" valueReference="343" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[27]">
      <Real unit="m/s" derivative="139"/>
    </ScalarVariable>
    <!-- 344 -->
    <ScalarVariable name="der(state.span[1].w[28])" valueReference="344" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[28]">
      <Real unit="m/s" derivative="140"/>
    </ScalarVariable>
    <!-- 345 -->
    <ScalarVariable name="der(state.span[1].w[29])" valueReference="345" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[29]">
      <Real unit="m/s" derivative="141"/>
    </ScalarVariable>
    <!-- 346 -->
    <ScalarVariable name="der(state.span[1].w[30])" valueReference="346" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[30]">
      <Real unit="m/s" derivative="142"/>
    </ScalarVariable>
    <!-- 347 -->
    <ScalarVariable name="der(state.span[1].w[31])" valueReference="347" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[31]">
      <Real unit="m/s" derivative="143"/>
    </ScalarVariable>
    <!-- 348 -->
    <ScalarVariable name="der(state.span[1].w[32])" valueReference="348" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[32]">
      <Real unit="m/s" derivative="144"/>
    </ScalarVariable>
    <!-- 349 -->
    <ScalarVariable name="der(state.span[1].w[33])" valueReference="349" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[33]">
      <Real unit="m/s" derivative="145"/>
    </ScalarVariable>
    <!-- 350 -->
    <ScalarVariable name="der(state.span[1].w[34])" valueReference="350" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[34]">
      <Real unit="m/s" derivative="146"/>
    </ScalarVariable>
    <!-- 351 -->
    <ScalarVariable name="der(state.span[1].w[35])" valueReference="351" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[35]">
      <Real unit="m/s" derivative="147"/>
    </ScalarVariable>
    <!-- 352 -->
    <ScalarVariable name="der(state.span[1].w[36])" valueReference="352" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[36]">
      <Real unit="m/s" derivative="148"/>
    </ScalarVariable>
    <!-- 353 -->
    <ScalarVariable name="der(state.span[1].w[37])" valueReference="353" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[37]">
      <Real unit="m/s" derivative="149"/>
    </ScalarVariable>
    <!-- 354 -->
    <ScalarVariable name="der(state.span[1].w[38])" valueReference="354" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[38]">
      <Real unit="m/s" derivative="150"/>
    </ScalarVariable>
    <!-- 355 -->
    <ScalarVariable name="der(state.span[1].w[39])" valueReference="355" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[39]">
      <Real unit="m/s" derivative="151"/>
    </ScalarVariable>
    <!-- 356 -->
    <ScalarVariable name="der(state.span[1].w[40])" valueReference="356" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[40]">
      <Real unit="m/s" derivative="152"/>
    </ScalarVariable>
    <!-- 357 -->
    <ScalarVariable name="der(state.span[1].w[41])" valueReference="357" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[41]">
      <Real unit="m/s" derivative="153"/>
    </ScalarVariable>
    <!-- 358 -->
    <ScalarVariable name="der(state.span[1].w[42])" valueReference="358" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[42]">
      <Real unit="m/s" derivative="154"/>
    </ScalarVariable>
    <!-- 359 -->
    <ScalarVariable name="der(state.span[1].w[43])" valueReference="359" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[43]">
      <Real unit="m/s" derivative="155"/>
    </ScalarVariable>
    <!-- 360 -->
    <ScalarVariable name="der(state.span[1].w[44])" valueReference="360" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[44]">
      <Real unit="m/s" derivative="156"/>
    </ScalarVariable>
    <!-- 361 -->
    <ScalarVariable name="der(state.span[1].w[45])" valueReference="361" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[45]">
      <Real unit="m/s" derivative="157"/>
    </ScalarVariable>
    <!-- 362 -->
    <ScalarVariable name="der(state.span[1].w[46])" valueReference="362" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[46]">
      <Real unit="m/s" derivative="158"/>
    </ScalarVariable>
    <!-- 363 -->
    <ScalarVariable name="der(state.span[1].w[47])" valueReference="363" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[47]">
      <Real unit="m/s" derivative="159"/>
    </ScalarVariable>
    <!-- 364 -->
    <ScalarVariable name="der(state.span[1].w[48])" valueReference="364" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[48]">
      <Real unit="m/s" derivative="160"/>
    </ScalarVariable>
    <!-- 365 -->
    <ScalarVariable name="der(state.span[1].w[49])" valueReference="365" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].w[49]">
      <Real unit="m/s" derivative="161"/>
    </ScalarVariable>
    <!-- 366 -->
    <ScalarVariable name="der(state.span[1].wdot[1])" valueReference="366" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[1]">
      <Real unit="m/s2" derivative="162"/>
    </ScalarVariable>
    <!-- 367 -->
    <ScalarVariable name="der(state.span[1].wdot[2])" valueReference="367" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[2]">
      <Real unit="m/s2" derivative="163"/>
    </ScalarVariable>
    <!-- 368 -->
    <ScalarVariable name="der(state.span[1].wdot[3])" valueReference="368" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[3]">
      <Real unit="m/s2" derivative="164"/>
    </ScalarVariable>
    <!-- 369 -->
    <ScalarVariable name="der(state.span[1].wdot[4])" valueReference="369" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[4]">
      <Real unit="m/s2" derivative="165"/>
    </ScalarVariable>
    <!-- 370 -->
    <ScalarVariable name="der(state.span[1].wdot[5])" valueReference="370" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[5]">
      <Real unit="m/s2" derivative="166"/>
    </ScalarVariable>
    <!-- 371 -->
    <ScalarVariable name="der(state.span[1].wdot[6])" valueReference="371" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[6]">
      <Real unit="m/s2" derivative="167"/>
    </ScalarVariable>
    <!-- 372 -->
    <ScalarVariable name="der(state.span[1].wdot[7])" valueReference="372" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[7]">
      <Real unit="m/s2" derivative="168"/>
    </ScalarVariable>
    <!-- 373 -->
    <ScalarVariable name="der(state.span[1].wdot[8])" valueReference="373" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[8]">
      <Real unit="m/s2" derivative="169"/>
    </ScalarVariable>
    <!-- 374 -->
    <ScalarVariable name="der(state.span[1].wdot[9])" valueReference="374" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[9]">
      <Real unit="m/s2" derivative="170"/>
    </ScalarVariable>
    <!-- 375 -->
    <ScalarVariable name="der(state.span[1].wdot[10])" valueReference="375" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[10]">
      <Real unit="m/s2" derivative="171"/>
    </ScalarVariable>
    <!-- 376 -->
    <ScalarVariable name="der(state.span[1].wdot[11])" valueReference="376" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[11]">
      <Real unit="m/s2" derivative="172"/>
    </ScalarVariable>
    <!-- 377 -->
    <ScalarVariable name="der(state.span[1].wdot[12])" valueReference="377" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[12]">
      <Real unit="m/s2" derivative="173"/>
    </ScalarVariable>
    <!-- 378 -->
    <ScalarVariable name="der(state.span[1].wdot[13])" valueReference="378" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[13]">
      <Real unit="m/s2" derivative="174"/>
    </ScalarVariable>
    <!-- 379 -->
    <ScalarVariable name="der(state.span[1].wdot[14])" valueReference="379" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[14]">
      <Real unit="m/s2" derivative="175"/>
    </ScalarVariable>
    <!-- 380 -->
    <ScalarVariable name="der(state.span[1].wdot[15])" valueReference="380" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[15]">
      <Real unit="m/s2" derivative="176"/>
    </ScalarVariable>
    <!-- 381 -->
    <ScalarVariable name="der(state.span[1].wdot[16])" valueReference="381" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[16]">
      <Real unit="m/s2" derivative="177"/>
    </ScalarVariable>
    <!-- 382 -->
    <ScalarVariable name="der(state.span[1].wdot[17])" valueReference="382" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[17]">
      <Real unit="m/s2" derivative="178"/>
    </ScalarVariable>
    <!-- 383 -->
    <ScalarVariable name="der(state.span[1].wdot[18])" valueReference="383" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[18]">
      <Real unit="m/s2" derivative="179"/>
    </ScalarVariable>
    <!-- 384 -->
    <ScalarVariable name="der(state.span[1].wdot[19])" valueReference="384" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[19]">
      <Real unit="m/s2" derivative="180"/>
    </ScalarVariable>
    <!-- 385 -->
    <ScalarVariable name="der(state.span[1].wdot[20])" valueReference="385" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[20]">
      <Real unit="m/s2" derivative="181"/>
    </ScalarVariable>
    <!-- 386 -->
    <ScalarVariable name="der(state.span[1].wdot[21])" valueReference="386" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[21]">
      <Real unit="m/s2" derivative="182"/>
    </ScalarVariable>
    <!-- 387 -->
    <ScalarVariable name="der(state.span[1].wdot[22])" valueReference="387" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[22]">
      <Real unit="m/s2" derivative="183"/>
    </ScalarVariable>
    <!-- 388 -->
    <ScalarVariable name="der(state.span[1].wdot[23])" valueReference="388" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[23]">
      <Real unit="m/s2" derivative="184"/>
    </ScalarVariable>
    <!-- 389 -->
    <ScalarVariable name="der(state.span[1].wdot[24])" valueReference="389" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[24]">
      <Real unit="m/s2" derivative="185"/>
    </ScalarVariable>
    <!-- 390 -->
    <ScalarVariable name="der(state.span[1].wdot[25])" valueReference="390" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[25]">
      <Real unit="m/s2" derivative="186"/>
    </ScalarVariable>
    <!-- 391 -->
    <ScalarVariable name="der(state.span[1].wdot[26])" valueReference="391" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[26]">
      <Real unit="m/s2" derivative="187"/>
    </ScalarVariable>
    <!-- 392 -->
    <ScalarVariable name="der(state.span[1].wdot[27])" valueReference="392" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[27]">
      <Real unit="m/s2" derivative="188"/>
    </ScalarVariable>
    <!-- 393 -->
    <ScalarVariable name="der(state.span[1].wdot[28])" valueReference="393" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[28]">
      <Real unit="m/s2" derivative="189"/>
    </ScalarVariable>
    <!-- 394 -->
    <ScalarVariable name="der(state.span[1].wdot[29])" valueReference="394" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[29]">
      <Real unit="m/s2" derivative="190"/>
    </ScalarVariable>
    <!-- 395 -->
    <ScalarVariable name="der(state.span[1].wdot[30])" valueReference="395" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[30]">
      <Real unit="m/s2" derivative="191"/>
    </ScalarVariable>
    <!-- 396 -->
    <ScalarVariable name="der(state.span[1].wdot[31])" valueReference="396" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[31]">
      <Real unit="m/s2" derivative="192"/>
    </ScalarVariable>
    <!-- 397 -->
    <ScalarVariable name="der(state.span[1].wdot[32])" valueReference="397" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[32]">
      <Real unit="m/s2" derivative="193"/>
    </ScalarVariable>
    <!-- 398 -->
    <ScalarVariable name="der(state.span[1].wdot[33])" valueReference="398" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[33]">
      <Real unit="m/s2" derivative="194"/>
    </ScalarVariable>
    <!-- 399 -->
    <ScalarVariable name="der(state.span[1].wdot[34])" valueReference="399" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[34]">
      <Real unit="m/s2" derivative="195"/>
    </ScalarVariable>
    <!-- 400 -->
    <ScalarVariable name="der(state.span[1].wdot[35])" valueReference="400" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[35]">
      <Real unit="m/s2" derivative="196"/>
    </ScalarVariable>
    <!-- 401 -->
    <ScalarVariable name="der(state.span[1].wdot[36])" valueReference="401" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[36]">
      <Real unit="m/s2" derivative="197"/>
    </ScalarVariable>
    <!-- 402 -->
    <ScalarVariable name="der(state.span[1].wdot[37])" valueReference="402" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[37]">
      <Real unit="m/s2" derivative="198"/>
    </ScalarVariable>
    <!-- 403 -->
    <ScalarVariable name="der(state.span[1].wdot[38])" valueReference="403" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[38]">
      <Real unit="m/s2" derivative="199"/>
    </ScalarVariable>
    <!-- 404 -->
    <ScalarVariable name="der(state.span[1].wdot[39])" valueReference="404" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[39]">
      <Real unit="m/s2" derivative="200"/>
    </ScalarVariable>
    <!-- 405 -->
    <ScalarVariable name="der(state.span[1].wdot[40])" valueReference="405" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[40]">
      <Real unit="m/s2" derivative="201"/>
    </ScalarVariable>
    <!-- 406 -->
    <ScalarVariable name="der(state.span[1].wdot[41])" valueReference="406" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[41]">
      <Real unit="m/s2" derivative="202"/>
    </ScalarVariable>
    <!-- 407 -->
    <ScalarVariable name="der(state.span[1].wdot[42])" valueReference="407" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[42]">
      <Real unit="m/s2" derivative="203"/>
    </ScalarVariable>
    <!-- 408 -->
    <ScalarVariable name="der(state.span[1].wdot[43])" valueReference="408" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[43]">
      <Real unit="m/s2" derivative="204"/>
    </ScalarVariable>
    <!-- 409 -->
    <ScalarVariable name="der(state.span[1].wdot[44])" valueReference="409" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[44]">
      <Real unit="m/s2" derivative="205"/>
    </ScalarVariable>
    <!-- 410 -->
    <ScalarVariable name="der(state.span[1].wdot[45])" valueReference="410" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[45]">
      <Real unit="m/s2" derivative="206"/>
    </ScalarVariable>
    <!-- 411 -->
    <ScalarVariable name="der(state.span[1].wdot[46])" valueReference="411" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[46]">
      <Real unit="m/s2" derivative="207"/>
    </ScalarVariable>
    <!-- 412 -->
    <ScalarVariable name="der(state.span[1].wdot[47])" valueReference="412" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[47]">
      <Real unit="m/s2" derivative="208"/>
    </ScalarVariable>
    <!-- 413 -->
    <ScalarVariable name="der(state.span[1].wdot[48])" valueReference="413" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[48]">
      <Real unit="m/s2" derivative="209"/>
    </ScalarVariable>
    <!-- 414 -->
    <ScalarVariable name="der(state.span[1].wdot[49])" valueReference="414" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[1].wdot[49]">
      <Real unit="m/s2" derivative="210"/>
    </ScalarVariable>
    <!-- 415 -->
    <ScalarVariable name="der(state.span[2].w[1])" valueReference="415" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[1]">
      <Real unit="m/s" derivative="211"/>
    </ScalarVariable>
    <!-- 416 -->
    <ScalarVariable name="der(state.span[2].w[2])" valueReference="416" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[2]">
      <Real unit="m/s" derivative="212"/>
    </ScalarVariable>
    <!-- 417 -->
    <ScalarVariable name="der(state.span[2].w[3])" valueReference="417" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[3]">
      <Real unit="m/s" derivative="213"/>
    </ScalarVariable>
    <!-- 418 -->
    <ScalarVariable name="der(state.span[2].w[4])" valueReference="418" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[4]">
      <Real unit="m/s" derivative="214"/>
    </ScalarVariable>
    <!-- 419 -->
    <ScalarVariable name="der(state.span[2].w[5])" valueReference="419" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[5]">
      <Real unit="m/s" derivative="215"/>
    </ScalarVariable>
    <!-- 420 -->
    <ScalarVariable name="der(state.span[2].w[6])" valueReference="420" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[6]">
      <Real unit="m/s" derivative="216"/>
    </ScalarVariable>
    <!-- 421 -->
    <ScalarVariable name="der(state.span[2].w[7])" valueReference="421" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[7]">
      <Real unit="m/s" derivative="217"/>
    </ScalarVariable>
    <!-- 422 -->
    <ScalarVariable name="der(state.span[2].w[8])" valueReference="422" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[8]">
      <Real unit="m/s" derivative="218"/>
    </ScalarVariable>
    <!-- 423 -->
    <ScalarVariable name="der(state.span[2].w[9])" valueReference="423" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[9]">
      <Real unit="m/s" derivative="219"/>
    </ScalarVariable>
    <!-- 424 -->
    <ScalarVariable name="der(state.span[2].w[10])" valueReference="424" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[10]">
      <Real unit="m/s" derivative="220"/>
    </ScalarVariable>
    <!-- 425 -->
    <ScalarVariable name="der(state.span[2].w[11])" valueReference="425" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[11]">
      <Real unit="m/s" derivative="221"/>
    </ScalarVariable>
    <!-- 426 -->
    <ScalarVariable name="der(state.span[2].w[12])" valueReference="426" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[12]">
      <Real unit="m/s" derivative="222"/>
    </ScalarVariable>
    <!-- 427 -->
    <ScalarVariable name="der(state.span[2].w[13])" valueReference="427" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[13]">
      <Real unit="m/s" derivative="223"/>
    </ScalarVariable>
    <!-- 428 -->
    <ScalarVariable name="der(state.span[2].w[14])" valueReference="428" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[14]">
      <Real unit="m/s" derivative="224"/>
    </ScalarVariable>
    <!-- 429 -->
    <ScalarVariable name="der(state.span[2].w[15])" valueReference="429" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[15]">
      <Real unit="m/s" derivative="225"/>
    </ScalarVariable>
    <!-- 430 -->
    <ScalarVariable name="der(state.span[2].w[16])" valueReference="430" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[16]">
      <Real unit="m/s" derivative="226"/>
    </ScalarVariable>
    <!-- 431 -->
    <ScalarVariable name="der(state.span[2].w[17])" valueReference="431" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[17]">
      <Real unit="m/s" derivative="227"/>
    </ScalarVariable>
    <!-- 432 -->
    <ScalarVariable name="der(state.span[2].w[18])" valueReference="432" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[18]">
      <Real unit="m/s" derivative="228"/>
    </ScalarVariable>
    <!-- 433 -->
    <ScalarVariable name="der(state.span[2].w[19])" valueReference="433" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[19]">
      <Real unit="m/s" derivative="229"/>
    </ScalarVariable>
    <!-- 434 -->
    <ScalarVariable name="der(state.span[2].w[20])" valueReference="434" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[20]">
      <Real unit="m/s" derivative="230"/>
    </ScalarVariable>
    <!-- 435 -->
    <ScalarVariable name="der(state.span[2].w[21])" valueReference="435" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[21]">
      <Real unit="m/s" derivative="231"/>
    </ScalarVariable>
    <!-- 436 -->
    <ScalarVariable name="der(state.span[2].w[22])" valueReference="436" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[22]">
      <Real unit="m/s" derivative="232"/>
    </ScalarVariable>
    <!-- 437 -->
    <ScalarVariable name="der(state.span[2].w[23])" valueReference="437" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[23]">
      <Real unit="m/s" derivative="233"/>
    </ScalarVariable>
    <!-- 438 -->
    <ScalarVariable name="der(state.span[2].w[24])" valueReference="438" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[24]">
      <Real unit="m/s" derivative="234"/>
    </ScalarVariable>
    <!-- 439 -->
    <ScalarVariable name="der(state.span[2].w[25])" valueReference="439" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[25]">
      <Real unit="m/s" derivative="235"/>
    </ScalarVariable>
    <!-- 440 -->
    <ScalarVariable name="der(state.span[2].w[26])" valueReference="440" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[26]">
      <Real unit="m/s" derivative="236"/>
    </ScalarVariable>
    <!-- 441 -->
    <ScalarVariable name="der(state.span[2].w[27])" valueReference="441" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[27]">
      <Real unit="m/s" derivative="237"/>
    </ScalarVariable>
    <!-- 442 -->
    <ScalarVariable name="der(state.span[2].w[28])" valueReference="442" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[28]">
      <Real unit="m/s" derivative="238"/>
    </ScalarVariable>
    <!-- 443 -->
    <ScalarVariable name="der(state.span[2].w[29])" valueReference="443" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[29]">
      <Real unit="m/s" derivative="239"/>
    </ScalarVariable>
    <!-- 444 -->
    <ScalarVariable name="der(state.span[2].w[30])" valueReference="444" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[30]">
      <Real unit="m/s" derivative="240"/>
    </ScalarVariable>
    <!-- 445 -->
    <ScalarVariable name="der(state.span[2].w[31])" valueReference="445" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[31]">
      <Real unit="m/s" derivative="241"/>
    </ScalarVariable>
    <!-- 446 -->
    <ScalarVariable name="der(state.span[2].w[32])" valueReference="446" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[32]">
      <Real unit="m/s" derivative="242"/>
    </ScalarVariable>
    <!-- 447 -->
    <ScalarVariable name="der(state.span[2].w[33])" valueReference="447" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[33]">
      <Real unit="m/s" derivative="243"/>
    </ScalarVariable>
    <!-- 448 -->
    <ScalarVariable name="der(state.span[2].w[34])" valueReference="448" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[34]">
      <Real unit="m/s" derivative="244"/>
    </ScalarVariable>
    <!-- 449 -->
    <ScalarVariable name="der(state.span[2].w[35])" valueReference="449" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[35]">
      <Real unit="m/s" derivative="245"/>
    </ScalarVariable>
    <!-- 450 -->
    <ScalarVariable name="der(state.span[2].w[36])" valueReference="450" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[36]">
      <Real unit="m/s" derivative="246"/>
    </ScalarVariable>
    <!-- 451 -->
    <ScalarVariable name="der(state.span[2].w[37])" valueReference="451" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[37]">
      <Real unit="m/s" derivative="247"/>
    </ScalarVariable>
    <!-- 452 -->
    <ScalarVariable name="der(state.span[2].w[38])" valueReference="452" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[38]">
      <Real unit="m/s" derivative="248"/>
    </ScalarVariable>
    <!-- 453 -->
    <ScalarVariable name="der(state.span[2].w[39])" valueReference="453" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[39]">
      <Real unit="m/s" derivative="249"/>
    </ScalarVariable>
    <!-- 454 -->
    <ScalarVariable name="der(state.span[2].w[40])" valueReference="454" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[40]">
      <Real unit="m/s" derivative="250"/>
    </ScalarVariable>
    <!-- 455 -->
    <ScalarVariable name="der(state.span[2].w[41])" valueReference="455" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[41]">
      <Real unit="m/s" derivative="251"/>
    </ScalarVariable>
    <!-- 456 -->
    <ScalarVariable name="der(state.span[2].w[42])" valueReference="456" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[42]">
      <Real unit="m/s" derivative="252"/>
    </ScalarVariable>
    <!-- 457 -->
    <ScalarVariable name="der(state.span[2].w[43])" valueReference="457" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[43]">
      <Real unit="m/s" derivative="253"/>
    </ScalarVariable>
    <!-- 458 -->
    <ScalarVariable name="der(state.span[2].w[44])" valueReference="458" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[44]">
      <Real unit="m/s" derivative="254"/>
    </ScalarVariable>
    <!-- 459 -->
    <ScalarVariable name="der(state.span[2].w[45])" valueReference="459" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[45]">
      <Real unit="m/s" derivative="255"/>
    </ScalarVariable>
    <!-- 460 -->
    <ScalarVariable name="der(state.span[2].w[46])" valueReference="460" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[46]">
      <Real unit="m/s" derivative="256"/>
    </ScalarVariable>
    <!-- 461 -->
    <ScalarVariable name="der(state.span[2].w[47])" valueReference="461" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[47]">
      <Real unit="m/s" derivative="257"/>
    </ScalarVariable>
    <!-- 462 -->
    <ScalarVariable name="der(state.span[2].w[48])" valueReference="462" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[48]">
      <Real unit="m/s" derivative="258"/>
    </ScalarVariable>
    <!-- 463 -->
    <ScalarVariable name="der(state.span[2].w[49])" valueReference="463" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].w[49]">
      <Real unit="m/s" derivative="259"/>
    </ScalarVariable>
    <!-- 464 -->
    <ScalarVariable name="der(state.span[2].wdot[1])" valueReference="464" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[1]">
      <Real unit="m/s2" derivative="260"/>
    </ScalarVariable>
    <!-- 465 -->
    <ScalarVariable name="der(state.span[2].wdot[2])" valueReference="465" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[2]">
      <Real unit="m/s2" derivative="261"/>
    </ScalarVariable>
    <!-- 466 -->
    <ScalarVariable name="der(state.span[2].wdot[3])" valueReference="466" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[3]">
      <Real unit="m/s2" derivative="262"/>
    </ScalarVariable>
    <!-- 467 -->
    <ScalarVariable name="der(state.span[2].wdot[4])" valueReference="467" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[4]">
      <Real unit="m/s2" derivative="263"/>
    </ScalarVariable>
    <!-- 468 -->
    <ScalarVariable name="der(state.span[2].wdot[5])" valueReference="468" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[5]">
      <Real unit="m/s2" derivative="264"/>
    </ScalarVariable>
    <!-- 469 -->
    <ScalarVariable name="der(state.span[2].wdot[6])" valueReference="469" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[6]">
      <Real unit="m/s2" derivative="265"/>
    </ScalarVariable>
    <!-- 470 -->
    <ScalarVariable name="der(state.span[2].wdot[7])" valueReference="470" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[7]">
      <Real unit="m/s2" derivative="266"/>
    </ScalarVariable>
    <!-- 471 -->
    <ScalarVariable name="der(state.span[2].wdot[8])" valueReference="471" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[8]">
      <Real unit="m/s2" derivative="267"/>
    </ScalarVariable>
    <!-- 472 -->
    <ScalarVariable name="der(state.span[2].wdot[9])" valueReference="472" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[9]">
      <Real unit="m/s2" derivative="268"/>
    </ScalarVariable>
    <!-- 473 -->
    <ScalarVariable name="der(state.span[2].wdot[10])" valueReference="473" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[10]">
      <Real unit="m/s2" derivative="269"/>
    </ScalarVariable>
    <!-- 474 -->
    <ScalarVariable name="der(state.span[2].wdot[11])" valueReference="474" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[11]">
      <Real unit="m/s2" derivative="270"/>
    </ScalarVariable>
    <!-- 475 -->
    <ScalarVariable name="der(state.span[2].wdot[12])" valueReference="475" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[12]">
      <Real unit="m/s2" derivative="271"/>
    </ScalarVariable>
    <!-- 476 -->
    <ScalarVariable name="der(state.span[2].wdot[13])" valueReference="476" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[13]">
      <Real unit="m/s2" derivative="272"/>
    </ScalarVariable>
    <!-- 477 -->
    <ScalarVariable name="der(state.span[2].wdot[14])" valueReference="477" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[14]">
      <Real unit="m/s2" derivative="273"/>
    </ScalarVariable>
    <!-- 478 -->
    <ScalarVariable name="der(state.span[2].wdot[15])" valueReference="478" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[15]">
      <Real unit="m/s2" derivative="274"/>
    </ScalarVariable>
    <!-- 479 -->
    <ScalarVariable name="der(state.span[2].wdot[16])" valueReference="479" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[16]">
      <Real unit="m/s2" derivative="275"/>
    </ScalarVariable>
    <!-- 480 -->
    <ScalarVariable name="der(state.span[2].wdot[17])" valueReference="480" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[17]">
      <Real unit="m/s2" derivative="276"/>
    </ScalarVariable>
    <!-- 481 -->
    <ScalarVariable name="der(state.span[2].wdot[18])" valueReference="481" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[18]">
      <Real unit="m/s2" derivative="277"/>
    </ScalarVariable>
    <!-- 482 -->
    <ScalarVariable name="der(state.span[2].wdot[19])" valueReference="482" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[19]">
      <Real unit="m/s2" derivative="278"/>
    </ScalarVariable>
    <!-- 483 -->
    <ScalarVariable name="der(state.span[2].wdot[20])" valueReference="483" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[20]">
      <Real unit="m/s2" derivative="279"/>
    </ScalarVariable>
    <!-- 484 -->
    <ScalarVariable name="der(state.span[2].wdot[21])" valueReference="484" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[21]">
      <Real unit="m/s2" derivative="280"/>
    </ScalarVariable>
    <!-- 485 -->
    <ScalarVariable name="der(state.span[2].wdot[22])" valueReference="485" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[22]">
      <Real unit="m/s2" derivative="281"/>
    </ScalarVariable>
    <!-- 486 -->
    <ScalarVariable name="der(state.span[2].wdot[23])" valueReference="486" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[23]">
      <Real unit="m/s2" derivative="282"/>
    </ScalarVariable>
    <!-- 487 -->
    <ScalarVariable name="der(state.span[2].wdot[24])" valueReference="487" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[24]">
      <Real unit="m/s2" derivative="283"/>
    </ScalarVariable>
    <!-- 488 -->
    <ScalarVariable name="der(state.span[2].wdot[25])" valueReference="488" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[25]">
      <Real unit="m/s2" derivative="284"/>
    </ScalarVariable>
    <!-- 489 -->
    <ScalarVariable name="der(state.span[2].wdot[26])" valueReference="489" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[26]">
      <Real unit="m/s2" derivative="285"/>
    </ScalarVariable>
    <!-- 490 -->
    <ScalarVariable name="der(state.span[2].wdot[27])" valueReference="490" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[27]">
      <Real unit="m/s2" derivative="286"/>
    </ScalarVariable>
    <!-- 491 -->
    <ScalarVariable name="der(state.span[2].wdot[28])" valueReference="491" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[28]">
      <Real unit="m/s2" derivative="287"/>
    </ScalarVariable>
    <!-- 492 -->
    <ScalarVariable name="der(state.span[2].wdot[29])" valueReference="492" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[29]">
      <Real unit="m/s2" derivative="288"/>
    </ScalarVariable>
    <!-- 493 -->
    <ScalarVariable name="der(state.span[2].wdot[30])" valueReference="493" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[30]">
      <Real unit="m/s2" derivative="289"/>
    </ScalarVariable>
    <!-- 494 -->
    <ScalarVariable name="der(state.span[2].wdot[31])" valueReference="494" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[31]">
      <Real unit="m/s2" derivative="290"/>
    </ScalarVariable>
    <!-- 495 -->
    <ScalarVariable name="der(state.span[2].wdot[32])" valueReference="495" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[32]">
      <Real unit="m/s2" derivative="291"/>
    </ScalarVariable>
    <!-- 496 -->
    <ScalarVariable name="der(state.span[2].wdot[33])" valueReference="496" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[33]">
      <Real unit="m/s2" derivative="292"/>
    </ScalarVariable>
    <!-- 497 -->
    <ScalarVariable name="der(state.span[2].wdot[34])" valueReference="497" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[34]">
      <Real unit="m/s2" derivative="293"/>
    </ScalarVariable>
    <!-- 498 -->
    <ScalarVariable name="der(state.span[2].wdot[35])" valueReference="498" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[35]">
      <Real unit="m/s2" derivative="294"/>
    </ScalarVariable>
    <!-- 499 -->
    <ScalarVariable name="der(state.span[2].wdot[36])" valueReference="499" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[36]">
      <Real unit="m/s2" derivative="295"/>
    </ScalarVariable>
    <!-- 500 -->
    <ScalarVariable name="der(state.span[2].wdot[37])" valueReference="500" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[37]">
      <Real unit="m/s2" derivative="296"/>
    </ScalarVariable>
    <!-- 501 -->
    <ScalarVariable name="der(state.span[2].wdot[38])" valueReference="501" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[38]">
      <Real unit="m/s2" derivative="297"/>
    </ScalarVariable>
    <!-- 502 -->
    <ScalarVariable name="der(state.span[2].wdot[39])" valueReference="502" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[39]">
      <Real unit="m/s2" derivative="298"/>
    </ScalarVariable>
    <!-- 503 -->
    <ScalarVariable name="der(state.span[2].wdot[40])" valueReference="503" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[40]">
      <Real unit="m/s2" derivative="299"/>
    </ScalarVariable>
    <!-- 504 -->
    <ScalarVariable name="der(state.span[2].wdot[41])" valueReference="504" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[41]">
      <Real unit="m/s2" derivative="300"/>
    </ScalarVariable>
    <!-- 505 -->
    <ScalarVariable name="der(state.span[2].wdot[42])" valueReference="505" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[42]">
      <Real unit="m/s2" derivative="301"/>
    </ScalarVariable>
    <!-- 506 -->
    <ScalarVariable name="der(state.span[2].wdot[43])" valueReference="506" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[43]">
      <Real unit="m/s2" derivative="302"/>
    </ScalarVariable>
    <!-- 507 -->
    <ScalarVariable name="der(state.span[2].wdot[44])" valueReference="507" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[44]">
      <Real unit="m/s2" derivative="303"/>
    </ScalarVariable>
    <!-- 508 -->
    <ScalarVariable name="der(state.span[2].wdot[45])" valueReference="508" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[45]">
      <Real unit="m/s2" derivative="304"/>
    </ScalarVariable>
    <!-- 509 -->
    <ScalarVariable name="der(state.span[2].wdot[46])" valueReference="509" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[46]">
      <Real unit="m/s2" derivative="305"/>
    </ScalarVariable>
    <!-- 510 -->
    <ScalarVariable name="der(state.span[2].wdot[47])" valueReference="510" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[47]">
      <Real unit="m/s2" derivative="306"/>
    </ScalarVariable>
    <!-- 511 -->
    <ScalarVariable name="der(state.span[2].wdot[48])" valueReference="511" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[48]">
      <Real unit="m/s2" derivative="307"/>
    </ScalarVariable>
    <!-- 512 -->
    <ScalarVariable name="der(state.span[2].wdot[49])" valueReference="512" causality="local" variability="continuous" initial="calculated" description="time derivative of state.span[2].wdot[49]">
      <Real unit="m/s2" derivative="308"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="66" dependencies="105 106 108 111"/>
      <Unknown index="67" dependencies="62 105 106 108"/>
      <Unknown index="68" dependencies="62 105 106 108 111"/>
      <Unknown index="69" dependencies="60 124 125"/>
      <Unknown index="70" dependencies="137"/>
      <Unknown index="71" dependencies="149 150"/>
      <Unknown index="72" dependencies="60 137"/>
      <Unknown index="73" dependencies="60 105 137"/>
      <Unknown index="74" dependencies="60 62 63 105 106 108 111 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210"/>
      <Unknown index="75" dependencies="62 105 106 108 111"/>
      <Unknown index="76"/>
      <Unknown index="77" dependencies="108 109 110 112"/>
      <Unknown index="78" dependencies="62 108 109 110"/>
      <Unknown index="79" dependencies="62 108 109 110 112"/>
      <Unknown index="80" dependencies="61 222 223"/>
      <Unknown index="81" dependencies="235"/>
      <Unknown index="82" dependencies="247 248"/>
      <Unknown index="83" dependencies="61 235"/>
      <Unknown index="84" dependencies="61 109 235"/>
      <Unknown index="85" dependencies="61 62 64 108 109 110 112 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308"/>
      <Unknown index="86" dependencies="62 108 109 110 112"/>
      <Unknown index="87"/>
      <Unknown index="88" dependencies="62 105 106"/>
      <Unknown index="89" dependencies="105"/>
      <Unknown index="90" dependencies="105"/>
      <Unknown index="91" dependencies="105"/>
      <Unknown index="92" dependencies="62 105 106"/>
      <Unknown index="93" dependencies="58 62 65 105 106 108 111"/>
      <Unknown index="94" dependencies="62 108"/>
      <Unknown index="95" dependencies="107"/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies="62 108"/>
      <Unknown index="99" dependencies="62 109 110"/>
      <Unknown index="100" dependencies="109"/>
      <Unknown index="101" dependencies="109"/>
      <Unknown index="102" dependencies="109"/>
      <Unknown index="103" dependencies="62 109 110"/>
      <Unknown index="104" dependencies="59 62 65 108 109 110 112"/>
    </Outputs>
    <Derivatives>
      <Unknown index="309" dependencies="62 105 106"/>
      <Unknown index="310" dependencies="58 62 65 105 106 108 111"/>
      <Unknown index="311" dependencies="62 108"/>
      <Unknown index="312" dependencies="65 105 106 108 109 110 111 112"/>
      <Unknown index="313" dependencies="62 109 110"/>
      <Unknown index="314" dependencies="59 62 65 108 109 110 112"/>
      <Unknown index="315" dependencies="105 106 108 111"/>
      <Unknown index="316" dependencies="105 106 108 109 110 111 112"/>
      <Unknown index="317" dependencies="162"/>
      <Unknown index="318" dependencies="163"/>
      <Unknown index="319" dependencies="164"/>
      <Unknown index="320" dependencies="165"/>
      <Unknown index="321" dependencies="166"/>
      <Unknown index="322" dependencies="167"/>
      <Unknown index="323" dependencies="168"/>
      <Unknown index="324" dependencies="169"/>
      <Unknown index="325" dependencies="170"/>
      <Unknown index="326" dependencies="171"/>
      <Unknown index="327" dependencies="172"/>
      <Unknown index="328" dependencies="173"/>
      <Unknown index="329" dependencies="174"/>
      <Unknown index="330" dependencies="175"/>
      <Unknown index="331" dependencies="176"/>
      <Unknown index="332" dependencies="177"/>
      <Unknown index="333" dependencies="178"/>
      <Unknown index="334" dependencies="179"/>
      <Unknown index="335" dependencies="180"/>
      <Unknown index="336" dependencies="181"/>
      <Unknown index="337" dependencies="182"/>
      <Unknown index="338" dependencies="183"/>
      <Unknown index="339" dependencies="184"/>
      <Unknown index="340" dependencies="185"/>
      <Unknown index="341" dependencies="186"/>
      <Unknown index="342" dependencies="187"/>
      <Unknown index="343" dependencies="188"/>
      <Unknown index="344" dependencies="189"/>
      <Unknown index="345" dependencies="190"/>
      <Unknown index="346" dependencies="191"/>
      <Unknown index="347" dependencies="192"/>
      <Unknown index="348" dependencies="193"/>
      <Unknown index="349" dependencies="194"/>
      <Unknown index="350" dependencies="195"/>
      <Unknown index="351" dependencies="196"/>
      <Unknown index="352" dependencies="197"/>
      <Unknown index="353" dependencies="198"/>
      <Unknown index="354" dependencies="199"/>
      <Unknown index="355" dependencies="200"/>
      <Unknown index="356" dependencies="201"/>
      <Unknown index="357" dependencies="202"/>
      <Unknown index="358" dependencies="203"/>
      <Unknown index="359" dependencies="204"/>
      <Unknown index="360" dependencies="205"/>
      <Unknown index="361" dependencies="206"/>
      <Unknown index="362" dependencies="207"/>
      <Unknown index="363" dependencies="208"/>
      <Unknown index="364" dependencies="209"/>
      <Unknown index="365" dependencies="210"/>
      <Unknown index="366" dependencies="58 60 62 63 65 105 106 108 109 110 111 112 113 114 163"/>
      <Unknown index="367" dependencies="58 62 65 105 106 108 109 110 111 112 113 114 115 162 164"/>
      <Unknown index="368" dependencies="58 62 65 105 106 108 109 110 111 112 114 115 116 163 165"/>
      <Unknown index="369" dependencies="58 62 65 105 106 108 109 110 111 112 115 116 117 164 166"/>
      <Unknown index="370" dependencies="58 62 65 105 106 108 109 110 111 112 116 117 118 165 167"/>
      <Unknown index="371" dependencies="58 62 65 105 106 108 109 110 111 112 117 118 119 166 168"/>
      <Unknown index="372" dependencies="58 62 65 105 106 108 109 110 111 112 118 119 120 167 169"/>
      <Unknown index="373" dependencies="58 62 65 105 106 108 109 110 111 112 119 120 121 168 170"/>
      <Unknown index="374" dependencies="58 62 65 105 106 108 109 110 111 112 120 121 122 169 171"/>
      <Unknown index="375" dependencies="58 62 65 105 106 108 109 110 111 112 121 122 123 170 172"/>
      <Unknown index="376" dependencies="58 62 65 105 106 108 109 110 111 112 122 123 124 171 173"/>
      <Unknown index="377" dependencies="58 62 65 105 106 108 109 110 111 112 123 124 125 172 174"/>
      <Unknown index="378" dependencies="58 62 65 105 106 108 109 110 111 112 124 125 126 173 175"/>
      <Unknown index="379" dependencies="58 62 65 105 106 108 109 110 111 112 125 126 127 174 176"/>
      <Unknown index="380" dependencies="58 62 65 105 106 108 109 110 111 112 126 127 128 175 177"/>
      <Unknown index="381" dependencies="58 62 65 105 106 108 109 110 111 112 127 128 129 176 178"/>
      <Unknown index="382" dependencies="58 62 65 105 106 108 109 110 111 112 128 129 130 177 179"/>
      <Unknown index="383" dependencies="58 62 65 105 106 108 109 110 111 112 129 130 131 178 180"/>
      <Unknown index="384" dependencies="58 62 65 105 106 108 109 110 111 112 130 131 132 179 181"/>
      <Unknown index="385" dependencies="58 62 65 105 106 108 109 110 111 112 131 132 133 180 182"/>
      <Unknown index="386" dependencies="58 62 65 105 106 108 109 110 111 112 132 133 134 181 183"/>
      <Unknown index="387" dependencies="58 62 65 105 106 108 109 110 111 112 133 134 135 182 184"/>
      <Unknown index="388" dependencies="58 62 65 105 106 108 109 110 111 112 134 135 136 183 185"/>
      <Unknown index="389" dependencies="58 62 65 105 106 108 109 110 111 112 135 136 137 184 186"/>
      <Unknown index="390" dependencies="58 62 65 105 106 108 109 110 111 112 136 137 138 185 187"/>
      <Unknown index="391" dependencies="58 62 65 105 106 108 109 110 111 112 137 138 139 186 188"/>
      <Unknown index="392" dependencies="58 62 65 105 106 108 109 110 111 112 138 139 140 187 189"/>
      <Unknown index="393" dependencies="58 62 65 105 106 108 109 110 111 112 139 140 141 188 190"/>
      <Unknown index="394" dependencies="58 62 65 105 106 108 109 110 111 112 140 141 142 189 191"/>
      <Unknown index="395" dependencies="58 62 65 105 106 108 109 110 111 112 141 142 143 190 192"/>
      <Unknown index="396" dependencies="58 62 65 105 106 108 109 110 111 112 142 143 144 191 193"/>
      <Unknown index="397" dependencies="58 62 65 105 106 108 109 110 111 112 143 144 145 192 194"/>
      <Unknown index="398" dependencies="58 62 65 105 106 108 109 110 111 112 144 145 146 193 195"/>
      <Unknown index="399" dependencies="58 62 65 105 106 108 109 110 111 112 145 146 147 194 196"/>
      <Unknown index="400" dependencies="58 62 65 105 106 108 109 110 111 112 146 147 148 195 197"/>
      <Unknown index="401" dependencies="58 62 65 105 106 108 109 110 111 112 147 148 149 196 198"/>
      <Unknown index="402" dependencies="58 62 65 105 106 108 109 110 111 112 148 149 150 197 199"/>
      <Unknown index="403" dependencies="58 62 65 105 106 108 109 110 111 112 149 150 151 198 200"/>
      <Unknown index="404" dependencies="58 62 65 105 106 108 109 110 111 112 150 151 152 199 201"/>
      <Unknown index="405" dependencies="58 62 65 105 106 108 109 110 111 112 151 152 153 200 202"/>
      <Unknown index="406" dependencies="58 62 65 105 106 108 109 110 111 112 152 153 154 201 203"/>
      <Unknown index="407" dependencies="58 62 65 105 106 108 109 110 111 112 153 154 155 202 204"/>
      <Unknown index="408" dependencies="58 62 65 105 106 108 109 110 111 112 154 155 156 203 205"/>
      <Unknown index="409" dependencies="58 62 65 105 106 108 109 110 111 112 155 156 157 204 206"/>
      <Unknown index="410" dependencies="58 62 65 105 106 108 109 110 111 112 156 157 158 205 207"/>
      <Unknown index="411" dependencies="58 62 65 105 106 108 109 110 111 112 157 158 159 206 208"/>
      <Unknown index="412" dependencies="58 62 65 105 106 108 109 110 111 112 158 159 160 207 209"/>
      <Unknown index="413" dependencies="58 62 65 105 106 108 109 110 111 112 159 160 161 208 210"/>
      <Unknown index="414" dependencies="58 62 65 105 106 108 109 110 111 112 160 161 209"/>
      <Unknown index="415" dependencies="260"/>
      <Unknown index="416" dependencies="261"/>
      <Unknown index="417" dependencies="262"/>
      <Unknown index="418" dependencies="263"/>
      <Unknown index="419" dependencies="264"/>
      <Unknown index="420" dependencies="265"/>
      <Unknown index="421" dependencies="266"/>
      <Unknown index="422" dependencies="267"/>
      <Unknown index="423" dependencies="268"/>
      <Unknown index="424" dependencies="269"/>
      <Unknown index="425" dependencies="270"/>
      <Unknown index="426" dependencies="271"/>
      <Unknown index="427" dependencies="272"/>
      <Unknown index="428" dependencies="273"/>
      <Unknown index="429" dependencies="274"/>
      <Unknown index="430" dependencies="275"/>
      <Unknown index="431" dependencies="276"/>
      <Unknown index="432" dependencies="277"/>
      <Unknown index="433" dependencies="278"/>
      <Unknown index="434" dependencies="279"/>
      <Unknown index="435" dependencies="280"/>
      <Unknown index="436" dependencies="281"/>
      <Unknown index="437" dependencies="282"/>
      <Unknown index="438" dependencies="283"/>
      <Unknown index="439" dependencies="284"/>
      <Unknown index="440" dependencies="285"/>
      <Unknown index="441" dependencies="286"/>
      <Unknown index="442" dependencies="287"/>
      <Unknown index="443" dependencies="288"/>
      <Unknown index="444" dependencies="289"/>
      <Unknown index="445" dependencies="290"/>
      <Unknown index="446" dependencies="291"/>
      <Unknown index="447" dependencies="292"/>
      <Unknown index="448" dependencies="293"/>
      <Unknown index="449" dependencies="294"/>
      <Unknown index="450" dependencies="295"/>
      <Unknown index="451" dependencies="296"/>
      <Unknown index="452" dependencies="297"/>
      <Unknown index="453" dependencies="298"/>
      <Unknown index="454" dependencies="299"/>
      <Unknown index="455" dependencies="300"/>
      <Unknown index="456" dependencies="301"/>
      <Unknown index="457" dependencies="302"/>
      <Unknown index="458" dependencies="303"/>
      <Unknown index="459" dependencies="304"/>
      <Unknown index="460" dependencies="305"/>
      <Unknown index="461" dependencies="306"/>
      <Unknown index="462" dependencies="307"/>
      <Unknown index="463" dependencies="308"/>
      <Unknown index="464" dependencies="59 61 62 64 65 105 106 108 109 110 111 112 211 212 261"/>
      <Unknown index="465" dependencies="59 62 65 105 106 108 109 110 111 112 211 212 213 260 262"/>
      <Unknown index="466" dependencies="59 62 65 105 106 108 109 110 111 112 212 213 214 261 263"/>
      <Unknown index="467" dependencies="59 62 65 105 106 108 109 110 111 112 213 214 215 262 264"/>
      <Unknown index="468" dependencies="59 62 65 105 106 108 109 110 111 112 214 215 216 263 265"/>
      <Unknown index="469" dependencies="59 62 65 105 106 108 109 110 111 112 215 216 217 264 266"/>
      <Unknown index="470" dependencies="59 62 65 105 106 108 109 110 111 112 216 217 218 265 267"/>
      <Unknown index="471" dependencies="59 62 65 105 106 108 109 110 111 112 217 218 219 266 268"/>
      <Unknown index="472" dependencies="59 62 65 105 106 108 109 110 111 112 218 219 220 267 269"/>
      <Unknown index="473" dependencies="59 62 65 105 106 108 109 110 111 112 219 220 221 268 270"/>
      <Unknown index="474" dependencies="59 62 65 105 106 108 109 110 111 112 220 221 222 269 271"/>
      <Unknown index="475" dependencies="59 62 65 105 106 108 109 110 111 112 221 222 223 270 272"/>
      <Unknown index="476" dependencies="59 62 65 105 106 108 109 110 111 112 222 223 224 271 273"/>
      <Unknown index="477" dependencies="59 62 65 105 106 108 109 110 111 112 223 224 225 272 274"/>
      <Unknown index="478" dependencies="59 62 65 105 106 108 109 110 111 112 224 225 226 273 275"/>
      <Unknown index="479" dependencies="59 62 65 105 106 108 109 110 111 112 225 226 227 274 276"/>
      <Unknown index="480" dependencies="59 62 65 105 106 108 109 110 111 112 226 227 228 275 277"/>
      <Unknown index="481" dependencies="59 62 65 105 106 108 109 110 111 112 227 228 229 276 278"/>
      <Unknown index="482" dependencies="59 62 65 105 106 108 109 110 111 112 228 229 230 277 279"/>
      <Unknown index="483" dependencies="59 62 65 105 106 108 109 110 111 112 229 230 231 278 280"/>
      <Unknown index="484" dependencies="59 62 65 105 106 108 109 110 111 112 230 231 232 279 281"/>
      <Unknown index="485" dependencies="59 62 65 105 106 108 109 110 111 112 231 232 233 280 282"/>
      <Unknown index="486" dependencies="59 62 65 105 106 108 109 110 111 112 232 233 234 281 283"/>
      <Unknown index="487" dependencies="59 62 65 105 106 108 109 110 111 112 233 234 235 282 284"/>
      <Unknown index="488" dependencies="59 62 65 105 106 108 109 110 111 112 234 235 236 283 285"/>
      <Unknown index="489" dependencies="59 62 65 105 106 108 109 110 111 112 235 236 237 284 286"/>
      <Unknown index="490" dependencies="59 62 65 105 106 108 109 110 111 112 236 237 238 285 287"/>
      <Unknown index="491" dependencies="59 62 65 105 106 108 109 110 111 112 237 238 239 286 288"/>
      <Unknown index="492" dependencies="59 62 65 105 106 108 109 110 111 112 238 239 240 287 289"/>
      <Unknown index="493" dependencies="59 62 65 105 106 108 109 110 111 112 239 240 241 288 290"/>
      <Unknown index="494" dependencies="59 62 65 105 106 108 109 110 111 112 240 241 242 289 291"/>
      <Unknown index="495" dependencies="59 62 65 105 106 108 109 110 111 112 241 242 243 290 292"/>
      <Unknown index="496" dependencies="59 62 65 105 106 108 109 110 111 112 242 243 244 291 293"/>
      <Unknown index="497" dependencies="59 62 65 105 106 108 109 110 111 112 243 244 245 292 294"/>
      <Unknown index="498" dependencies="59 62 65 105 106 108 109 110 111 112 244 245 246 293 295"/>
      <Unknown index="499" dependencies="59 62 65 105 106 108 109 110 111 112 245 246 247 294 296"/>
      <Unknown index="500" dependencies="59 62 65 105 106 108 109 110 111 112 246 247 248 295 297"/>
      <Unknown index="501" dependencies="59 62 65 105 106 108 109 110 111 112 247 248 249 296 298"/>
      <Unknown index="502" dependencies="59 62 65 105 106 108 109 110 111 112 248 249 250 297 299"/>
      <Unknown index="503" dependencies="59 62 65 105 106 108 109 110 111 112 249 250 251 298 300"/>
      <Unknown index="504" dependencies="59 62 65 105 106 108 109 110 111 112 250 251 252 299 301"/>
      <Unknown index="505" dependencies="59 62 65 105 106 108 109 110 111 112 251 252 253 300 302"/>
      <Unknown index="506" dependencies="59 62 65 105 106 108 109 110 111 112 252 253 254 301 303"/>
      <Unknown index="507" dependencies="59 62 65 105 106 108 109 110 111 112 253 254 255 302 304"/>
      <Unknown index="508" dependencies="59 62 65 105 106 108 109 110 111 112 254 255 256 303 305"/>
      <Unknown index="509" dependencies="59 62 65 105 106 108 109 110 111 112 255 256 257 304 306"/>
      <Unknown index="510" dependencies="59 62 65 105 106 108 109 110 111 112 256 257 258 305 307"/>
      <Unknown index="511" dependencies="59 62 65 105 106 108 109 110 111 112 257 258 259 306 308"/>
      <Unknown index="512" dependencies="59 62 65 105 106 108 109 110 111 112 258 259 307"/>
    </Derivatives>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
