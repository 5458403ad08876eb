<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="PelvicAssist"
  guid="{7ea2de08-ac53-820b-b68a-7dfcac2e4f4a}"
  description="Pelvis and passive pelvic assist device during treadmill walking: Newton–Euler dynamics of the pelvis (ψ, θ, φ) with six spring–mass rods and body-weight support, prescribed single-support gait (Fukuchi 2018, OpenSim gait2354), fixed-step RK4 landing on every stance switch"
  version="0.2.0"
  license="MIT"
  generationTool="pelvic-assist 0.2.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="9">
  <ModelExchange modelIdentifier="PelvicAssist" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="PelvicAssist" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="PelvicAssist.Preset">
      <Enumeration>
        <Item name="table2" value="0" description="the paper&apos;s Table 2 optimum (no pelvic ability, f_g = 675.6 N)"/>
        <Item name="none" value="1" description="no device: six inactive rods (k = 0, m = 0) and f_g = 0"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="PelvicAssist.Side">
      <Enumeration>
        <Item name="right" value="1" description="right leg in stance (cycle phase in [0, 0.5))"/>
        <Item name="left" value="2" description="left leg in stance (cycle phase in [0.5, 1))"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors: illegal call sequences, invalid arguments or parameter values, failed initialization (always reported)"/>
    <Category name="logStatusWarning" description="warnings: unknown log categories, the stance leg out of reach"/>
    <Category name="logFmiCall" description="every FMI function call with its arguments"/>
    <Category name="logEvents" description="simulation events: stance switches, divergence (Discard in Co-Simulation, terminateSimulation in Model Exchange; always reported), tunable parameter changes"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="2.88" stepSize="0.0072"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="time" valueReference="0" description="simulation time (the communication time)" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="device.rod[1].beta" valueReference="1" description="rod 1 beta (rad): rod direction in the pelvis transverse plane, u = (cos β, sin β, 0) in P" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="-1.22"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="device.rod[1].x_o" valueReference="2" description="rod 1 x_o (m): spring anchor X in the treadmill frame (+ right); √(x_o² + y_o²) ≥ 0.166 m" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="-5.0" max="5.0" start="0.35"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="device.rod[1].y_o" valueReference="3" description="rod 1 y_o (m): spring anchor Y in the treadmill frame (+ forward); √(x_o² + y_o²) ≥ 0.166 m" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="-5.0" max="5.0" start="-0.94"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="device.rod[1].z_o" valueReference="4" description="rod 1 z_o (m): spring anchor Z in the treadmill frame (+ up, 0 = mean pelvis COM height)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="-3.0" max="3.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="device.rod[1].k" valueReference="5" description="rod 1 k (N/m): spring stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="10000.0" nominal="100.0" start="110.96"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="device.rod[1].delta" valueReference="6" description="rod 1 delta (m): initial stretch δ: unstretched length L0 = L* − δ, L* the length at the start in the reference pose" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-0.32"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="device.rod[1].m" valueReference="7" description="rod 1 m (kg): point mass on the rod" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="20.0" start="1.5"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="device.rod[1].d_m" valueReference="8" description="rod 1 d_m (m): distance of the point mass from the pelvis COM along the rod" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="0.0" max="2.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="device.rod[1].d_s" valueReference="9" description="rod 1 d_s (m): distance of the spring attachment from the pelvis COM along the rod" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="2.0" start="0.98"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="device.rod[2].beta" valueReference="10" description="rod 2 beta (rad): rod direction in the pelvis transverse plane, u = (cos β, sin β, 0) in P" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="-0.95"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="device.rod[2].x_o" valueReference="11" description="rod 2 x_o (m): spring anchor X in the treadmill frame (+ right); √(x_o² + y_o²) ≥ 0.166 m" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="-5.0" max="5.0" start="0.51"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="device.rod[2].y_o" valueReference="12" description="rod 2 y_o (m): spring anchor Y in the treadmill frame (+ forward); √(x_o² + y_o²) ≥ 0.166 m" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="-5.0" max="5.0" start="-0.63"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="device.rod[2].z_o" valueReference="13" description="rod 2 z_o (m): spring anchor Z in the treadmill frame (+ up, 0 = mean pelvis COM height)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="-3.0" max="3.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="device.rod[2].k" valueReference="14" description="rod 2 k (N/m): spring stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="10000.0" nominal="100.0" start="120.63"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="device.rod[2].delta" valueReference="15" description="rod 2 delta (m): initial stretch δ: unstretched length L0 = L* − δ, L* the length at the start in the reference pose" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="0.35"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="device.rod[2].m" valueReference="16" description="rod 2 m (kg): point mass on the rod" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="20.0" start="1.5"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="device.rod[2].d_m" valueReference="17" description="rod 2 d_m (m): distance of the point mass from the pelvis COM along the rod" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="0.0" max="2.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="device.rod[2].d_s" valueReference="18" description="rod 2 d_s (m): distance of the spring attachment from the pelvis COM along the rod" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="2.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="device.rod[3].beta" valueReference="19" description="rod 3 beta (rad): rod direction in the pelvis transverse plane, u = (cos β, sin β, 0) in P" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="2.26"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="device.rod[3].x_o" valueReference="20" description="rod 3 x_o (m): spring anchor X in the treadmill frame (+ right); √(x_o² + y_o²) ≥ 0.166 m" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="-5.0" max="5.0" start="-0.68"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="device.rod[3].y_o" valueReference="21" description="rod 3 y_o (m): spring anchor Y in the treadmill frame (+ forward); √(x_o² + y_o²) ≥ 0.166 m" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="-5.0" max="5.0" start="0.67"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="device.rod[3].z_o" valueReference="22" description="rod 3 z_o (m): spring anchor Z in the treadmill frame (+ up, 0 = mean pelvis COM height)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="-3.0" max="3.0" start="0.38"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="device.rod[3].k" valueReference="23" description="rod 3 k (N/m): spring stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="10000.0" nominal="100.0" start="110.46"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="device.rod[3].delta" valueReference="24" description="rod 3 delta (m): initial stretch δ: unstretched length L0 = L* − δ, L* the length at the start in the reference pose" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="0.35"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="device.rod[3].m" valueReference="25" description="rod 3 m (kg): point mass on the rod" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="20.0" start="0.01"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="device.rod[3].d_m" valueReference="26" description="rod 3 d_m (m): distance of the point mass from the pelvis COM along the rod" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="0.0" max="2.0" start="0.35"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="device.rod[3].d_s" valueReference="27" description="rod 3 d_s (m): distance of the spring attachment from the pelvis COM along the rod" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="2.0" start="0.91"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="device.rod[4].beta" valueReference="28" description="rod 4 beta (rad): rod direction in the pelvis transverse plane, u = (cos β, sin β, 0) in P" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="-1.73"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="device.rod[4].x_o" valueReference="29" description="rod 4 x_o (m): spring anchor X in the treadmill frame (+ right); √(x_o² + y_o²) ≥ 0.166 m" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="-5.0" max="5.0" start="-0.14"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="device.rod[4].y_o" valueReference="30" description="rod 4 y_o (m): spring anchor Y in the treadmill frame (+ forward); √(x_o² + y_o²) ≥ 0.166 m" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="-5.0" max="5.0" start="-0.38"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="device.rod[4].z_o" valueReference="31" description="rod 4 z_o (m): spring anchor Z in the treadmill frame (+ up, 0 = mean pelvis COM height)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="-3.0" max="3.0" start="-0.01"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="device.rod[4].k" valueReference="32" description="rod 4 k (N/m): spring stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="10000.0" nominal="100.0" start="143.44"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="device.rod[4].delta" valueReference="33" description="rod 4 delta (m): initial stretch δ: unstretched length L0 = L* − δ, L* the length at the start in the reference pose" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="0.35"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="device.rod[4].m" valueReference="34" description="rod 4 m (kg): point mass on the rod" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="20.0" start="1.5"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="device.rod[4].d_m" valueReference="35" description="rod 4 d_m (m): distance of the point mass from the pelvis COM along the rod" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="0.0" max="2.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="device.rod[4].d_s" valueReference="36" description="rod 4 d_s (m): distance of the spring attachment from the pelvis COM along the rod" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="2.0" start="0.36"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="device.rod[5].beta" valueReference="37" description="rod 5 beta (rad): rod direction in the pelvis transverse plane, u = (cos β, sin β, 0) in P" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="1.08"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="device.rod[5].x_o" valueReference="38" description="rod 5 x_o (m): spring anchor X in the treadmill frame (+ right); √(x_o² + y_o²) ≥ 0.166 m" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="-5.0" max="5.0" start="1.36"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="device.rod[5].y_o" valueReference="39" description="rod 5 y_o (m): spring anchor Y in the treadmill frame (+ forward); √(x_o² + y_o²) ≥ 0.166 m" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="-5.0" max="5.0" start="0.62"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="device.rod[5].z_o" valueReference="40" description="rod 5 z_o (m): spring anchor Z in the treadmill frame (+ up, 0 = mean pelvis COM height)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="-3.0" max="3.0" start="0.25"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="device.rod[5].k" valueReference="41" description="rod 5 k (N/m): spring stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="10000.0" nominal="100.0" start="122.9"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="device.rod[5].delta" valueReference="42" description="rod 5 delta (m): initial stretch δ: unstretched length L0 = L* − δ, L* the length at the start in the reference pose" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="0.16"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="device.rod[5].m" valueReference="43" description="rod 5 m (kg): point mass on the rod" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="20.0" start="1.22"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="device.rod[5].d_m" valueReference="44" description="rod 5 d_m (m): distance of the point mass from the pelvis COM along the rod" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="0.0" max="2.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="device.rod[5].d_s" valueReference="45" description="rod 5 d_s (m): distance of the spring attachment from the pelvis COM along the rod" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="2.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="device.rod[6].beta" valueReference="46" description="rod 6 beta (rad): rod direction in the pelvis transverse plane, u = (cos β, sin β, 0) in P" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="-2.85"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="device.rod[6].x_o" valueReference="47" description="rod 6 x_o (m): spring anchor X in the treadmill frame (+ right); √(x_o² + y_o²) ≥ 0.166 m" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="-5.0" max="5.0" start="-1.04"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="device.rod[6].y_o" valueReference="48" description="rod 6 y_o (m): spring anchor Y in the treadmill frame (+ forward); √(x_o² + y_o²) ≥ 0.166 m" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="-5.0" max="5.0" start="-0.27"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="device.rod[6].z_o" valueReference="49" description="rod 6 z_o (m): spring anchor Z in the treadmill frame (+ up, 0 = mean pelvis COM height)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="-3.0" max="3.0" start="0.06"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="device.rod[6].k" valueReference="50" description="rod 6 k (N/m): spring stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="10000.0" nominal="100.0" start="150.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="device.rod[6].delta" valueReference="51" description="rod 6 delta (m): initial stretch δ: unstretched length L0 = L* − δ, L* the length at the start in the reference pose" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-0.1"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="device.rod[6].m" valueReference="52" description="rod 6 m (kg): point mass on the rod" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="20.0" start="1.16"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="device.rod[6].d_m" valueReference="53" description="rod 6 d_m (m): distance of the point mass from the pelvis COM along the rod" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="0.0" max="2.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="device.rod[6].d_s" valueReference="54" description="rod 6 d_s (m): distance of the spring attachment from the pelvis COM along the rod" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="2.0" start="0.97"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="device.f_g" valueReference="55" description="body-weight support, a vertical upward force at the pelvis COM (N); at most the subject&apos;s body weight M·g, checked at initialization (686.7 N for 70 kg)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" min="0.0" max="2943.0" nominal="500.0" start="675.6"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="device.preset" valueReference="56" description="design preset: sets every device.* design value that is not set explicitly (0 = table2, 1 = none)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="PelvicAssist.Preset" start="0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="subject.ability" valueReference="57" description="pelvic ability a: the patient produces a·τ_d of the healthy stance-hip torque τ_d (0 = none, 1 = healthy)" causality="parameter" variability="tunable" initial="exact">
      <Real min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="subject.mass" valueReference="58" description="body mass M (segment masses scale with it, Winter 2009)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="10.0" max="300.0" start="70.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="subject.height" valueReference="59" description="body height H (segment lengths scale with it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.8" max="2.5" start="1.74"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="subject.upper_body_inertia" valueReference="60" description="add the upper body&apos;s inertial force −m_u·a_G at the pelvis COM (false: its weight only, the paper&apos;s choice); applies to the healthy torque τ_d as well" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="gait.belt_speed" valueReference="61" description="treadmill belt speed v (the belt surface moves towards −Y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" max="3.0" start="0.6"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="gait.stride_time" valueReference="62" description="stride time T (one gait cycle; right stance for the first half)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.4" max="4.0" start="1.44"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="gait.harmonics" valueReference="63" description="Fourier harmonics of every prescribed gait signal (8 ≈ a 6 Hz low-pass at T = 1.44 s)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="24" start="8"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="objective.width_psi" valueReference="64" description="tunnel half-width d in the objective ∫ Σ ((q − q_d)/d)^n dt, for psi" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="1e-6" max="1.0" start="0.01"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="objective.width_theta" valueReference="65" description="tunnel half-width d in the objective ∫ Σ ((q − q_d)/d)^n dt, for theta" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="1e-6" max="1.0" start="0.005"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="objective.width_phi" valueReference="66" description="tunnel half-width d in the objective ∫ Σ ((q − q_d)/d)^n dt, for phi" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="1e-6" max="1.0" start="0.005"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="objective.exponent_psi" valueReference="67" description="tunnel exponent n in the objective (|x|^n), for psi" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="12" start="6"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="objective.exponent_theta" valueReference="68" description="tunnel exponent n in the objective (|x|^n), for theta" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="12" start="6"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="objective.exponent_phi" valueReference="69" description="tunnel exponent n in the objective (|x|^n), for phi" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="12" start="6"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="solver.max_step" valueReference="70" description="largest step of the fixed-step RK4 integrator; every interval between stance switches and requested times is cut into equal steps no longer than this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" max="0.1" start="0.0072"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="solver.divergence_limit" valueReference="71" description="the run stops as diverged when |ψ|, |θ| or |φ| exceeds this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.017453292519943295" max="1.4835298641951802" start="1.0471975511965976"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="input.hip_torque_x" valueReference="72" description="external stance-hip torque, x component (N frame), added to the patient&apos;s a·τ_d; held over each communication step" causality="input" variability="continuous">
      <Real unit="N.m" min="-10000.0" max="10000.0" nominal="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="input.hip_torque_y" valueReference="73" description="external stance-hip torque, y component (N frame), added to the patient&apos;s a·τ_d; held over each communication step" causality="input" variability="continuous">
      <Real unit="N.m" min="-10000.0" max="10000.0" nominal="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="input.hip_torque_z" valueReference="74" description="external stance-hip torque, z component (N frame), added to the patient&apos;s a·τ_d; held over each communication step" causality="input" variability="continuous">
      <Real unit="N.m" min="-10000.0" max="10000.0" nominal="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="input.support_force" valueReference="75" description="extra vertical (upward) support force at the pelvis COM, added to f_g; held over each communication step" causality="input" variability="continuous">
      <Real unit="N" min="-29430.0" max="29430.0" nominal="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="pelvis.psi" valueReference="76" description="pelvis angle ψ, pelvis rotation about Z (+ = right side forward)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="pelvis.theta" valueReference="77" description="pelvis angle θ, pelvis obliquity (+ = right side drops)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="pelvis.phi" valueReference="78" description="pelvis angle φ, pelvis tilt (+ = front rises, posterior tilt)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="pelvis.psi_dot" valueReference="79" description="rate of psi" causality="output" variability="continuous" initial="calculated">
      <Real derivative="77" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="pelvis.theta_dot" valueReference="80" description="rate of theta" causality="output" variability="continuous" initial="calculated">
      <Real derivative="78" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="pelvis.phi_dot" valueReference="81" description="rate of phi" causality="output" variability="continuous" initial="calculated">
      <Real derivative="79" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="pelvis.psi_ddot" valueReference="82" description="acceleration of psi (forward dynamics at the current state and inputs; 0 after a divergence)" causality="output" variability="continuous" initial="calculated">
      <Real derivative="80" unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="pelvis.theta_ddot" valueReference="83" description="acceleration of theta (forward dynamics at the current state and inputs; 0 after a divergence)" causality="output" variability="continuous" initial="calculated">
      <Real derivative="81" unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="pelvis.phi_ddot" valueReference="84" description="acceleration of phi (forward dynamics at the current state and inputs; 0 after a divergence)" causality="output" variability="continuous" initial="calculated">
      <Real derivative="82" unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="reference.psi" valueReference="85" description="desired psi of the healthy reference gait" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="reference.theta" valueReference="86" description="desired theta of the healthy reference gait" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="reference.phi" valueReference="87" description="desired phi of the healthy reference gait" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="reference.psi_dot" valueReference="88" description="desired rate of psi" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="reference.theta_dot" valueReference="89" description="desired rate of theta" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="reference.phi_dot" valueReference="90" description="desired rate of phi" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="error.psi" valueReference="91" description="tracking error psi − psi_d" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="error.theta" valueReference="92" description="tracking error theta − theta_d" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="error.phi" valueReference="93" description="tracking error phi − phi_d" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="objective.value" valueReference="94" description="running objective ∫ Σ ((q − q_d)/d)^n dt since the start time" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="stance.side" valueReference="95" description="stance leg (1 = right, 2 = left)" causality="output" variability="discrete" initial="calculated">
      <Enumeration declaredType="PelvicAssist.Side"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="hip.torque_patient_x" valueReference="96" description="stance-hip torque on the pelvis, a·τ_d + external input, x (N frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="hip.torque_patient_y" valueReference="97" description="stance-hip torque on the pelvis, a·τ_d + external input, y (N frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="hip.torque_patient_z" valueReference="98" description="stance-hip torque on the pelvis, a·τ_d + external input, z (N frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="hip.torque_needed_x" valueReference="99" description="healthy (needed) stance-hip torque τ_d of the reference gait without device, x (N frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="hip.torque_needed_y" valueReference="100" description="healthy (needed) stance-hip torque τ_d of the reference gait without device, y (N frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="hip.torque_needed_z" valueReference="101" description="healthy (needed) stance-hip torque τ_d of the reference gait without device, z (N frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="hip.force_x" valueReference="102" description="force of the stance thigh on the pelvis at the hip, x (N frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="hip.force_y" valueReference="103" description="force of the stance thigh on the pelvis at the hip, y (N frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="hip.force_z" valueReference="104" description="force of the stance thigh on the pelvis at the hip, z (N frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="device.moment_x" valueReference="105" description="moment of the springs on the pelvis about its COM, x (N frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="device.moment_y" valueReference="106" description="moment of the springs on the pelvis about its COM, y (N frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="device.moment_z" valueReference="107" description="moment of the springs on the pelvis about its COM, z (N frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="device.rod[1].length" valueReference="108" description="spring length of rod 1 (anchor to attachment)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="device.rod[1].tension" valueReference="109" description="spring tension of rod 1 (k·(L − L0); negative = compression)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="device.rod[2].length" valueReference="110" description="spring length of rod 2 (anchor to attachment)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="device.rod[2].tension" valueReference="111" description="spring tension of rod 2 (k·(L − L0); negative = compression)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="device.rod[3].length" valueReference="112" description="spring length of rod 3 (anchor to attachment)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="device.rod[3].tension" valueReference="113" description="spring tension of rod 3 (k·(L − L0); negative = compression)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="device.rod[4].length" valueReference="114" description="spring length of rod 4 (anchor to attachment)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="device.rod[4].tension" valueReference="115" description="spring tension of rod 4 (k·(L − L0); negative = compression)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="device.rod[5].length" valueReference="116" description="spring length of rod 5 (anchor to attachment)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="device.rod[5].tension" valueReference="117" description="spring tension of rod 5 (k·(L − L0); negative = compression)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="device.rod[6].length" valueReference="118" description="spring length of rod 6 (anchor to attachment)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="device.rod[6].tension" valueReference="119" description="spring tension of rod 6 (k·(L − L0); negative = compression)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="stance.ground_reaction_x" valueReference="120" description="ground reaction on the stance foot, x (N frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="stance.ground_reaction_y" valueReference="121" description="ground reaction on the stance foot, y (N frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="stance.ground_reaction_z" valueReference="122" description="ground reaction on the stance foot, z (N frame)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="stance.knee" valueReference="123" description="stance knee flexion (0 = full extension; straightens smoothly from reach ratio 0.99, straight from 1.02 on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="stance.ankle_x" valueReference="124" description="stance ankle angle about the belt&apos;s X axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="stance.ankle_y" valueReference="125" description="stance ankle angle about the shank&apos;s y axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="stance.hip_flexion" valueReference="126" description="stance hip flexion relative to the pelvis" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="stance.hip_adduction" valueReference="127" description="stance hip adduction relative to the pelvis" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="stance.hip_rotation" valueReference="128" description="stance hip rotation relative to the pelvis" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="stance.reach_ratio" valueReference="129" description="stance hip–ankle distance / leg length (&gt; 1: the leg cannot reach, knee reported straight from 1.02 on)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="device.rod[1].c" valueReference="130" description="rod 1 c (N.s/m): damper coefficient of a linear viscous damper in parallel with the spring: axial force c·dL/dt (0 = no damper, the paper&apos;s device)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="200.0" nominal="30.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="device.rod[2].c" valueReference="131" description="rod 2 c (N.s/m): damper coefficient of a linear viscous damper in parallel with the spring: axial force c·dL/dt (0 = no damper, the paper&apos;s device)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="200.0" nominal="30.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="device.rod[3].c" valueReference="132" description="rod 3 c (N.s/m): damper coefficient of a linear viscous damper in parallel with the spring: axial force c·dL/dt (0 = no damper, the paper&apos;s device)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="200.0" nominal="30.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="device.rod[4].c" valueReference="133" description="rod 4 c (N.s/m): damper coefficient of a linear viscous damper in parallel with the spring: axial force c·dL/dt (0 = no damper, the paper&apos;s device)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="200.0" nominal="30.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="device.rod[5].c" valueReference="134" description="rod 5 c (N.s/m): damper coefficient of a linear viscous damper in parallel with the spring: axial force c·dL/dt (0 = no damper, the paper&apos;s device)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="200.0" nominal="30.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="device.rod[6].c" valueReference="135" description="rod 6 c (N.s/m): damper coefficient of a linear viscous damper in parallel with the spring: axial force c·dL/dt (0 = no damper, the paper&apos;s device)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="200.0" nominal="30.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="gait.series.com_x.a0" valueReference="136" description="gait reference com_x_m: mean a0 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="1.7684151863631174e-18"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="gait.series.com_x.a[1]" valueReference="137" description="gait reference com_x_m: cosine coefficient a_1 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-0.028441289341307803"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="gait.series.com_x.b[1]" valueReference="138" description="gait reference com_x_m: sine coefficient b_1 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="0.02075135035319745"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="gait.series.com_x.a[2]" valueReference="139" description="gait reference com_x_m: cosine coefficient a_2 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="5.44274180690592e-19"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="gait.series.com_x.b[2]" valueReference="140" description="gait reference com_x_m: sine coefficient b_2 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="1.2105074653349464e-19"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="gait.series.com_x.a[3]" valueReference="141" description="gait reference com_x_m: cosine coefficient a_3 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-0.00016989197468671556"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="gait.series.com_x.b[3]" valueReference="142" description="gait reference com_x_m: sine coefficient b_3 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-0.0005109359346134668"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="gait.series.com_x.a[4]" valueReference="143" description="gait reference com_x_m: cosine coefficient a_4 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="7.295735743004293e-19"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="gait.series.com_x.b[4]" valueReference="144" description="gait reference com_x_m: sine coefficient b_4 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-8.686929939538904e-19"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="gait.series.com_x.a[5]" valueReference="145" description="gait reference com_x_m: cosine coefficient a_5 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="0.0005777789934073032"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="gait.series.com_x.b[5]" valueReference="146" description="gait reference com_x_m: sine coefficient b_5 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-0.0007627850725258581"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="gait.series.com_x.a[6]" valueReference="147" description="gait reference com_x_m: cosine coefficient a_6 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="1.0284454987275146e-18"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="gait.series.com_x.b[6]" valueReference="148" description="gait reference com_x_m: sine coefficient b_6 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="9.626483572132374e-19"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="gait.series.com_x.a[7]" valueReference="149" description="gait reference com_x_m: cosine coefficient a_7 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-0.0005747314692401227"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="gait.series.com_x.b[7]" valueReference="150" description="gait reference com_x_m: sine coefficient b_7 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="0.0005229805795509795"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="gait.series.com_x.a[8]" valueReference="151" description="gait reference com_x_m: cosine coefficient a_8 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-1.0291531879272752e-18"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="gait.series.com_x.b[8]" valueReference="152" description="gait reference com_x_m: sine coefficient b_8 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="1.0334836739652901e-18"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="gait.series.com_x.a[9]" valueReference="153" description="gait reference com_x_m: cosine coefficient a_9 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="0.000197074980758554"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="gait.series.com_x.b[9]" valueReference="154" description="gait reference com_x_m: sine coefficient b_9 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="0.0002605420882310789"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="gait.series.com_x.a[10]" valueReference="155" description="gait reference com_x_m: cosine coefficient a_10 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-1.4998801099063583e-18"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="gait.series.com_x.b[10]" valueReference="156" description="gait reference com_x_m: sine coefficient b_10 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-7.867734408475006e-20"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="gait.series.com_x.a[11]" valueReference="157" description="gait reference com_x_m: cosine coefficient a_11 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-0.0001895025517922189"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="gait.series.com_x.b[11]" valueReference="158" description="gait reference com_x_m: sine coefficient b_11 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-0.00013284853896230848"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="gait.series.com_x.a[12]" valueReference="159" description="gait reference com_x_m: cosine coefficient a_12 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-1.063736648813072e-18"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="gait.series.com_x.b[12]" valueReference="160" description="gait reference com_x_m: sine coefficient b_12 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-6.590394790913243e-19"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="gait.series.com_x.a[13]" valueReference="161" description="gait reference com_x_m: cosine coefficient a_13 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-6.30921462693698e-5"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="gait.series.com_x.b[13]" valueReference="162" description="gait reference com_x_m: sine coefficient b_13 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="0.0002494333149362595"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="gait.series.com_x.a[14]" valueReference="163" description="gait reference com_x_m: cosine coefficient a_14 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-1.2099163809258238e-18"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="gait.series.com_x.b[14]" valueReference="164" description="gait reference com_x_m: sine coefficient b_14 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="1.8593003396379327e-18"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="gait.series.com_x.a[15]" valueReference="165" description="gait reference com_x_m: cosine coefficient a_15 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="0.00014678834057678462"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="gait.series.com_x.b[15]" valueReference="166" description="gait reference com_x_m: sine coefficient b_15 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-9.272822574910806e-5"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="gait.series.com_x.a[16]" valueReference="167" description="gait reference com_x_m: cosine coefficient a_16 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-4.7964964996679e-19"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="gait.series.com_x.b[16]" valueReference="168" description="gait reference com_x_m: sine coefficient b_16 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-2.0741803315931704e-18"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="gait.series.com_x.a[17]" valueReference="169" description="gait reference com_x_m: cosine coefficient a_17 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-0.00013081310165651992"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="gait.series.com_x.b[17]" valueReference="170" description="gait reference com_x_m: sine coefficient b_17 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-2.7175200574215595e-5"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="gait.series.com_x.a[18]" valueReference="171" description="gait reference com_x_m: cosine coefficient a_18 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="2.819837898462644e-19"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="gait.series.com_x.b[18]" valueReference="172" description="gait reference com_x_m: sine coefficient b_18 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="1.8988745617252767e-18"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="gait.series.com_x.a[19]" valueReference="173" description="gait reference com_x_m: cosine coefficient a_19 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="7.746471508753074e-5"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="gait.series.com_x.b[19]" valueReference="174" description="gait reference com_x_m: sine coefficient b_19 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="0.00010215752257112266"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="gait.series.com_x.a[20]" valueReference="175" description="gait reference com_x_m: cosine coefficient a_20 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="6.307683989343479e-19"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="gait.series.com_x.b[20]" valueReference="176" description="gait reference com_x_m: sine coefficient b_20 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="6.892276889707191e-19"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="gait.series.com_x.a[21]" valueReference="177" description="gait reference com_x_m: cosine coefficient a_21 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="2.605401889116449e-5"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="gait.series.com_x.b[21]" valueReference="178" description="gait reference com_x_m: sine coefficient b_21 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-6.919913561110748e-5"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="gait.series.com_x.a[22]" valueReference="179" description="gait reference com_x_m: cosine coefficient a_22 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="2.5252077407091714e-19"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="gait.series.com_x.b[22]" valueReference="180" description="gait reference com_x_m: sine coefficient b_22 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="5.821747523687359e-20"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="gait.series.com_x.a[23]" valueReference="181" description="gait reference com_x_m: cosine coefficient a_23 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-4.674388856859644e-5"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="gait.series.com_x.b[23]" valueReference="182" description="gait reference com_x_m: sine coefficient b_23 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="4.663169522286353e-5"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="gait.series.com_x.a[24]" valueReference="183" description="gait reference com_x_m: cosine coefficient a_24 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="7.666467083416867e-20"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="gait.series.com_x.b[24]" valueReference="184" description="gait reference com_x_m: sine coefficient b_24 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="6.133173666733496e-19"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="gait.series.com_y.a0" valueReference="185" description="gait reference com_y_m: mean a0 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="-8.780705695355097e-19"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="gait.series.com_y.a[1]" valueReference="186" description="gait reference com_y_m: cosine coefficient a_1 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-1.0643141328967627e-18"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="gait.series.com_y.b[1]" valueReference="187" description="gait reference com_y_m: sine coefficient b_1 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="1.58895536275409e-18"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="gait.series.com_y.a[2]" valueReference="188" description="gait reference com_y_m: cosine coefficient a_2 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-0.006769135992415466"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="gait.series.com_y.b[2]" valueReference="189" description="gait reference com_y_m: sine coefficient b_2 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="0.0050967892417128615"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="gait.series.com_y.a[3]" valueReference="190" description="gait reference com_y_m: cosine coefficient a_3 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="1.9856273273672022e-18"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="gait.series.com_y.b[3]" valueReference="191" description="gait reference com_y_m: sine coefficient b_3 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-2.2975385691942617e-19"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="gait.series.com_y.a[4]" valueReference="192" description="gait reference com_y_m: cosine coefficient a_4 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-0.0020135218229821103"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="gait.series.com_y.b[4]" valueReference="193" description="gait reference com_y_m: sine coefficient b_4 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-0.0002832999090749945"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="gait.series.com_y.a[5]" valueReference="194" description="gait reference com_y_m: cosine coefficient a_5 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-1.5943777907174193e-19"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="gait.series.com_y.b[5]" valueReference="195" description="gait reference com_y_m: sine coefficient b_5 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-1.7096199312013016e-19"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="gait.series.com_y.a[6]" valueReference="196" description="gait reference com_y_m: cosine coefficient a_6 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="0.00031984233589344547"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="gait.series.com_y.b[6]" valueReference="197" description="gait reference com_y_m: sine coefficient b_6 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-0.00010754254781774083"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="gait.series.com_y.a[7]" valueReference="198" description="gait reference com_y_m: cosine coefficient a_7 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-6.156215616988912e-19"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="gait.series.com_y.b[7]" valueReference="199" description="gait reference com_y_m: sine coefficient b_7 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="1.6445142622916489e-18"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="gait.series.com_y.a[8]" valueReference="200" description="gait reference com_y_m: cosine coefficient a_8 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-4.855049818700587e-5"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="gait.series.com_y.b[8]" valueReference="201" description="gait reference com_y_m: sine coefficient b_8 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-0.0004820122402628212"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="gait.series.com_y.a[9]" valueReference="202" description="gait reference com_y_m: cosine coefficient a_9 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-3.214683787745387e-20"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="gait.series.com_y.b[9]" valueReference="203" description="gait reference com_y_m: sine coefficient b_9 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="1.7171121724837253e-18"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="gait.series.com_y.a[10]" valueReference="204" description="gait reference com_y_m: cosine coefficient a_10 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-0.00011284498336873261"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="gait.series.com_y.b[10]" valueReference="205" description="gait reference com_y_m: sine coefficient b_10 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="0.00039381401717346727"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="gait.series.com_y.a[11]" valueReference="206" description="gait reference com_y_m: cosine coefficient a_11 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-6.841586854762582e-19"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="gait.series.com_y.b[11]" valueReference="207" description="gait reference com_y_m: sine coefficient b_11 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-5.897738028031683e-19"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="gait.series.com_y.a[12]" valueReference="208" description="gait reference com_y_m: cosine coefficient a_12 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="0.000205368717087046"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="gait.series.com_y.b[12]" valueReference="209" description="gait reference com_y_m: sine coefficient b_12 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-4.0959543440025163e-5"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="gait.series.com_y.a[13]" valueReference="210" description="gait reference com_y_m: cosine coefficient a_13 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-1.4388657491831252e-18"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="gait.series.com_y.b[13]" valueReference="211" description="gait reference com_y_m: sine coefficient b_13 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-7.8619161327048175e-19"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="gait.series.com_y.a[14]" valueReference="212" description="gait reference com_y_m: cosine coefficient a_14 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-0.00019144820977371485"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="gait.series.com_y.b[14]" valueReference="213" description="gait reference com_y_m: sine coefficient b_14 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-3.2913513798244735e-5"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="gait.series.com_y.a[15]" valueReference="214" description="gait reference com_y_m: cosine coefficient a_15 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-5.506382354568716e-19"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="gait.series.com_y.b[15]" valueReference="215" description="gait reference com_y_m: sine coefficient b_15 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-9.748044947514129e-19"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="gait.series.com_y.a[16]" valueReference="216" description="gait reference com_y_m: cosine coefficient a_16 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="5.8705511904663706e-5"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="gait.series.com_y.b[16]" valueReference="217" description="gait reference com_y_m: sine coefficient b_16 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="0.0001738202709613544"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="gait.series.com_y.a[17]" valueReference="218" description="gait reference com_y_m: cosine coefficient a_17 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-2.6937917860729918e-19"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="gait.series.com_y.b[17]" valueReference="219" description="gait reference com_y_m: sine coefficient b_17 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-1.2323856671767957e-18"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="gait.series.com_y.a[18]" valueReference="220" description="gait reference com_y_m: cosine coefficient a_18 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-7.428788883375271e-6"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="gait.series.com_y.b[18]" valueReference="221" description="gait reference com_y_m: sine coefficient b_18 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-4.824495692767823e-5"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="gait.series.com_y.a[19]" valueReference="222" description="gait reference com_y_m: cosine coefficient a_19 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="4.964507775845362e-19"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="gait.series.com_y.b[19]" valueReference="223" description="gait reference com_y_m: sine coefficient b_19 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-3.915380994257942e-20"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="gait.series.com_y.a[20]" valueReference="224" description="gait reference com_y_m: cosine coefficient a_20 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-4.497796532772687e-5"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="gait.series.com_y.b[20]" valueReference="225" description="gait reference com_y_m: sine coefficient b_20 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="4.2412914780929093e-5"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="gait.series.com_y.a[21]" valueReference="226" description="gait reference com_y_m: cosine coefficient a_21 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="3.330443073201318e-19"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="gait.series.com_y.b[21]" valueReference="227" description="gait reference com_y_m: sine coefficient b_21 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="4.646932347339499e-19"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="gait.series.com_y.a[22]" valueReference="228" description="gait reference com_y_m: cosine coefficient a_22 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="2.7546457465388396e-5"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="gait.series.com_y.b[22]" valueReference="229" description="gait reference com_y_m: sine coefficient b_22 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-7.439787882831195e-6"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="gait.series.com_y.a[23]" valueReference="230" description="gait reference com_y_m: cosine coefficient a_23 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-2.9336226514112455e-20"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="gait.series.com_y.b[23]" valueReference="231" description="gait reference com_y_m: sine coefficient b_23 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="2.189214233542637e-19"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="gait.series.com_y.a[24]" valueReference="232" description="gait reference com_y_m: cosine coefficient a_24 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-4.311605840380972e-5"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="gait.series.com_y.b[24]" valueReference="233" description="gait reference com_y_m: sine coefficient b_24 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-9.02116677984018e-5"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="gait.series.com_z.a0" valueReference="234" description="gait reference com_z_m: mean a0 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="-1.0390414589573112e-18"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="gait.series.com_z.a[1]" valueReference="235" description="gait reference com_z_m: cosine coefficient a_1 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="8.643627151280711e-19"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="gait.series.com_z.b[1]" valueReference="236" description="gait reference com_z_m: sine coefficient b_1 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="2.739852137423017e-19"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="gait.series.com_z.a[2]" valueReference="237" description="gait reference com_z_m: cosine coefficient a_2 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-0.009752933125751213"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="gait.series.com_z.b[2]" valueReference="238" description="gait reference com_z_m: sine coefficient b_2 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-0.007831038766292788"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="gait.series.com_z.a[3]" valueReference="239" description="gait reference com_z_m: cosine coefficient a_3 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-2.1167099323230296e-18"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="gait.series.com_z.b[3]" valueReference="240" description="gait reference com_z_m: sine coefficient b_3 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-5.047551900235217e-19"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="gait.series.com_z.a[4]" valueReference="241" description="gait reference com_z_m: cosine coefficient a_4 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-0.0005920204070810664"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="gait.series.com_z.b[4]" valueReference="242" description="gait reference com_z_m: sine coefficient b_4 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="0.00011669353981851422"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="gait.series.com_z.a[5]" valueReference="243" description="gait reference com_z_m: cosine coefficient a_5 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-6.538863612088641e-19"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="gait.series.com_z.b[5]" valueReference="244" description="gait reference com_z_m: sine coefficient b_5 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-1.474422608174124e-20"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="gait.series.com_z.a[6]" valueReference="245" description="gait reference com_z_m: cosine coefficient a_6 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-0.0003846270657088758"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="gait.series.com_z.b[6]" valueReference="246" description="gait reference com_z_m: sine coefficient b_6 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="3.1855166767955306e-5"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="gait.series.com_z.a[7]" valueReference="247" description="gait reference com_z_m: cosine coefficient a_7 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="6.221316324133243e-20"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="gait.series.com_z.b[7]" valueReference="248" description="gait reference com_z_m: sine coefficient b_7 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="5.116890711442033e-19"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="gait.series.com_z.a[8]" valueReference="249" description="gait reference com_z_m: cosine coefficient a_8 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="0.00016283301461818877"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="gait.series.com_z.b[8]" valueReference="250" description="gait reference com_z_m: sine coefficient b_8 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-0.00013502234035661038"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="gait.series.com_z.a[9]" valueReference="251" description="gait reference com_z_m: cosine coefficient a_9 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="3.856763372069172e-19"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="gait.series.com_z.b[9]" valueReference="252" description="gait reference com_z_m: sine coefficient b_9 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="1.2760652976039703e-18"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="gait.series.com_z.a[10]" valueReference="253" description="gait reference com_z_m: cosine coefficient a_10 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="7.972897525784129e-5"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="gait.series.com_z.b[10]" valueReference="254" description="gait reference com_z_m: sine coefficient b_10 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="9.788965495180716e-5"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="gait.series.com_z.a[11]" valueReference="255" description="gait reference com_z_m: cosine coefficient a_11 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="1.5045734865926492e-18"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="gait.series.com_z.b[11]" valueReference="256" description="gait reference com_z_m: sine coefficient b_11 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-2.2113000329344595e-19"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="gait.series.com_z.a[12]" valueReference="257" description="gait reference com_z_m: cosine coefficient a_12 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="3.969992320721907e-5"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="gait.series.com_z.b[12]" valueReference="258" description="gait reference com_z_m: sine coefficient b_12 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="4.892226093996319e-5"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="gait.series.com_z.a[13]" valueReference="259" description="gait reference com_z_m: cosine coefficient a_13 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="1.3616504397138273e-18"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="gait.series.com_z.b[13]" valueReference="260" description="gait reference com_z_m: sine coefficient b_13 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-6.469305769134162e-19"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="gait.series.com_z.a[14]" valueReference="261" description="gait reference com_z_m: cosine coefficient a_14 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="2.4799556589741187e-6"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="gait.series.com_z.b[14]" valueReference="262" description="gait reference com_z_m: sine coefficient b_14 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="1.4780892386824346e-5"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="gait.series.com_z.a[15]" valueReference="263" description="gait reference com_z_m: cosine coefficient a_15 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-5.930945600568401e-19"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="gait.series.com_z.b[15]" valueReference="264" description="gait reference com_z_m: sine coefficient b_15 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-1.6309571904131698e-18"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="gait.series.com_z.a[16]" valueReference="265" description="gait reference com_z_m: cosine coefficient a_16 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="8.518780518834025e-6"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="gait.series.com_z.b[16]" valueReference="266" description="gait reference com_z_m: sine coefficient b_16 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="1.8843707455687913e-5"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="gait.series.com_z.a[17]" valueReference="267" description="gait reference com_z_m: cosine coefficient a_17 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="1.0593887304523158e-19"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="gait.series.com_z.b[17]" valueReference="268" description="gait reference com_z_m: sine coefficient b_17 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-1.1590860056121758e-18"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="gait.series.com_z.a[18]" valueReference="269" description="gait reference com_z_m: cosine coefficient a_18 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-1.0488433893398619e-5"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="gait.series.com_z.b[18]" valueReference="270" description="gait reference com_z_m: sine coefficient b_18 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="9.338612540766915e-6"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="gait.series.com_z.a[19]" valueReference="271" description="gait reference com_z_m: cosine coefficient a_19 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-1.1390179909312556e-18"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="gait.series.com_z.b[19]" valueReference="272" description="gait reference com_z_m: sine coefficient b_19 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="2.730105331538308e-19"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="gait.series.com_z.a[20]" valueReference="273" description="gait reference com_z_m: cosine coefficient a_20 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="1.5447337471273047e-5"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="gait.series.com_z.b[20]" valueReference="274" description="gait reference com_z_m: sine coefficient b_20 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="1.3441358608344603e-6"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="gait.series.com_z.a[21]" valueReference="275" description="gait reference com_z_m: cosine coefficient a_21 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-8.087963071730876e-19"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="gait.series.com_z.b[21]" valueReference="276" description="gait reference com_z_m: sine coefficient b_21 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="1.1799360087987072e-19"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="gait.series.com_z.a[22]" valueReference="277" description="gait reference com_z_m: cosine coefficient a_22 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-1.1287960136742358e-5"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="gait.series.com_z.b[22]" valueReference="278" description="gait reference com_z_m: sine coefficient b_22 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="2.87316564661813e-6"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="gait.series.com_z.a[23]" valueReference="279" description="gait reference com_z_m: cosine coefficient a_23 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="1.1355853017569706e-19"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="gait.series.com_z.b[23]" valueReference="280" description="gait reference com_z_m: sine coefficient b_23 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-2.717083697800757e-19"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="gait.series.com_z.a[24]" valueReference="281" description="gait reference com_z_m: cosine coefficient a_24 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-1.6575090929244606e-5"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="gait.series.com_z.b[24]" valueReference="282" description="gait reference com_z_m: sine coefficient b_24 (m) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.0" max="2.0" start="-9.52697741771707e-6"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="gait.series.psi_d.a0" valueReference="283" description="gait reference psi_d_rad: mean a0 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="2.982782957410592e-18"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="gait.series.psi_d.a[1]" valueReference="284" description="gait reference psi_d_rad: cosine coefficient a_1 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.005178675672123536"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="gait.series.psi_d.b[1]" valueReference="285" description="gait reference psi_d_rad: sine coefficient b_1 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.05788443926043336"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="gait.series.psi_d.a[2]" valueReference="286" description="gait reference psi_d_rad: cosine coefficient a_2 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-3.703044041770679e-18"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="gait.series.psi_d.b[2]" valueReference="287" description="gait reference psi_d_rad: sine coefficient b_2 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.9379122115900834e-18"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="gait.series.psi_d.a[3]" valueReference="288" description="gait reference psi_d_rad: cosine coefficient a_3 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.008510015142445707"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="gait.series.psi_d.b[3]" valueReference="289" description="gait reference psi_d_rad: sine coefficient b_3 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0007170164698608112"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="gait.series.psi_d.a[4]" valueReference="290" description="gait reference psi_d_rad: cosine coefficient a_4 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="2.1825409343422153e-18"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="gait.series.psi_d.b[4]" valueReference="291" description="gait reference psi_d_rad: sine coefficient b_4 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="7.068064296148427e-18"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="gait.series.psi_d.a[5]" valueReference="292" description="gait reference psi_d_rad: cosine coefficient a_5 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.004311428487843178"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="gait.series.psi_d.b[5]" valueReference="293" description="gait reference psi_d_rad: sine coefficient b_5 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.005213098124958251"/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="gait.series.psi_d.a[6]" valueReference="294" description="gait reference psi_d_rad: cosine coefficient a_6 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="2.269652769080262e-18"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="gait.series.psi_d.b[6]" valueReference="295" description="gait reference psi_d_rad: sine coefficient b_6 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.4675333690514668e-18"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="gait.series.psi_d.a[7]" valueReference="296" description="gait reference psi_d_rad: cosine coefficient a_7 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="9.26799353323944e-5"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="gait.series.psi_d.b[7]" valueReference="297" description="gait reference psi_d_rad: sine coefficient b_7 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0028604534699434706"/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="gait.series.psi_d.a[8]" valueReference="298" description="gait reference psi_d_rad: cosine coefficient a_8 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-6.95054085422076e-19"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="gait.series.psi_d.b[8]" valueReference="299" description="gait reference psi_d_rad: sine coefficient b_8 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.6884094433718682e-18"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="gait.series.psi_d.a[9]" valueReference="300" description="gait reference psi_d_rad: cosine coefficient a_9 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.001140083187308726"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="gait.series.psi_d.b[9]" valueReference="301" description="gait reference psi_d_rad: sine coefficient b_9 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0005664461917318906"/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="gait.series.psi_d.a[10]" valueReference="302" description="gait reference psi_d_rad: cosine coefficient a_10 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-4.735307061037281e-18"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="gait.series.psi_d.b[10]" valueReference="303" description="gait reference psi_d_rad: sine coefficient b_10 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="3.855785643640846e-19"/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="gait.series.psi_d.a[11]" valueReference="304" description="gait reference psi_d_rad: cosine coefficient a_11 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0003400629441957125"/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="gait.series.psi_d.b[11]" valueReference="305" description="gait reference psi_d_rad: sine coefficient b_11 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.00019697638728242387"/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="gait.series.psi_d.a[12]" valueReference="306" description="gait reference psi_d_rad: cosine coefficient a_12 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.7643683357589327e-18"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="gait.series.psi_d.b[12]" valueReference="307" description="gait reference psi_d_rad: sine coefficient b_12 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.4153956270559782e-18"/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="gait.series.psi_d.a[13]" valueReference="308" description="gait reference psi_d_rad: cosine coefficient a_13 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-2.327520892381593e-5"/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="gait.series.psi_d.b[13]" valueReference="309" description="gait reference psi_d_rad: sine coefficient b_13 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-3.418095096151588e-5"/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="gait.series.psi_d.a[14]" valueReference="310" description="gait reference psi_d_rad: cosine coefficient a_14 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-2.729283782951794e-18"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="gait.series.psi_d.b[14]" valueReference="311" description="gait reference psi_d_rad: sine coefficient b_14 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="3.2821830583583867e-18"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="gait.series.psi_d.a[15]" valueReference="312" description="gait reference psi_d_rad: cosine coefficient a_15 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-2.3110018049873252e-5"/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="gait.series.psi_d.b[15]" valueReference="313" description="gait reference psi_d_rad: sine coefficient b_15 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="6.783691072664856e-6"/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="gait.series.psi_d.a[16]" valueReference="314" description="gait reference psi_d_rad: cosine coefficient a_16 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-2.0510609764467273e-18"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="gait.series.psi_d.b[16]" valueReference="315" description="gait reference psi_d_rad: sine coefficient b_16 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="3.693442898921035e-18"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="gait.series.psi_d.a[17]" valueReference="316" description="gait reference psi_d_rad: cosine coefficient a_17 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.2476386449488111e-5"/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="gait.series.psi_d.b[17]" valueReference="317" description="gait reference psi_d_rad: sine coefficient b_17 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="2.3274263282883228e-5"/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="gait.series.psi_d.a[18]" valueReference="318" description="gait reference psi_d_rad: cosine coefficient a_18 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="3.390191204718033e-18"/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="gait.series.psi_d.b[18]" valueReference="319" description="gait reference psi_d_rad: sine coefficient b_18 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="2.1110191079571172e-18"/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="gait.series.psi_d.a[19]" valueReference="320" description="gait reference psi_d_rad: cosine coefficient a_19 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.541891212095083e-5"/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="gait.series.psi_d.b[19]" valueReference="321" description="gait reference psi_d_rad: sine coefficient b_19 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="2.8170111002879797e-5"/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="gait.series.psi_d.a[20]" valueReference="322" description="gait reference psi_d_rad: cosine coefficient a_20 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.0224244879894726e-18"/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="gait.series.psi_d.b[20]" valueReference="323" description="gait reference psi_d_rad: sine coefficient b_20 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.913825231998482e-18"/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="gait.series.psi_d.a[21]" valueReference="324" description="gait reference psi_d_rad: cosine coefficient a_21 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.1223055079369548e-5"/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="gait.series.psi_d.b[21]" valueReference="325" description="gait reference psi_d_rad: sine coefficient b_21 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.842326580598128e-5"/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="gait.series.psi_d.a[22]" valueReference="326" description="gait reference psi_d_rad: cosine coefficient a_22 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="7.128569282589478e-19"/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="gait.series.psi_d.b[22]" valueReference="327" description="gait reference psi_d_rad: sine coefficient b_22 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-9.490981227564177e-19"/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="gait.series.psi_d.a[23]" valueReference="328" description="gait reference psi_d_rad: cosine coefficient a_23 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.6545064919549284e-5"/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="gait.series.psi_d.b[23]" valueReference="329" description="gait reference psi_d_rad: sine coefficient b_23 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="2.5363360070939882e-5"/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="gait.series.psi_d.a[24]" valueReference="330" description="gait reference psi_d_rad: cosine coefficient a_24 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-6.32243957285535e-19"/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="gait.series.psi_d.b[24]" valueReference="331" description="gait reference psi_d_rad: sine coefficient b_24 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="4.13989222504511e-19"/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="gait.series.theta_d.a0" valueReference="332" description="gait reference theta_d_rad: mean a0 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="1.5791677797069867e-18"/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="gait.series.theta_d.a[1]" valueReference="333" description="gait reference theta_d_rad: cosine coefficient a_1 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.03576307604950267"/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="gait.series.theta_d.b[1]" valueReference="334" description="gait reference theta_d_rad: sine coefficient b_1 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.044859684750509055"/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="gait.series.theta_d.a[2]" valueReference="335" description="gait reference theta_d_rad: cosine coefficient a_2 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="4.897998568836958e-18"/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="gait.series.theta_d.b[2]" valueReference="336" description="gait reference theta_d_rad: sine coefficient b_2 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.8500541858425557e-18"/>
    </ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="gait.series.theta_d.a[3]" valueReference="337" description="gait reference theta_d_rad: cosine coefficient a_3 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.013650690853283296"/>
    </ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="gait.series.theta_d.b[3]" valueReference="338" description="gait reference theta_d_rad: sine coefficient b_3 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0013582384472498586"/>
    </ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="gait.series.theta_d.a[4]" valueReference="339" description="gait reference theta_d_rad: cosine coefficient a_4 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-4.199919727664032e-18"/>
    </ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="gait.series.theta_d.b[4]" valueReference="340" description="gait reference theta_d_rad: sine coefficient b_4 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-3.508811666075794e-18"/>
    </ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="gait.series.theta_d.a[5]" valueReference="341" description="gait reference theta_d_rad: cosine coefficient a_5 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0016055356976097121"/>
    </ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="gait.series.theta_d.b[5]" valueReference="342" description="gait reference theta_d_rad: sine coefficient b_5 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0009882850783473358"/>
    </ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="gait.series.theta_d.a[6]" valueReference="343" description="gait reference theta_d_rad: cosine coefficient a_6 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-5.3433867271750095e-18"/>
    </ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="gait.series.theta_d.b[6]" valueReference="344" description="gait reference theta_d_rad: sine coefficient b_6 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-5.622061475626585e-19"/>
    </ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="gait.series.theta_d.a[7]" valueReference="345" description="gait reference theta_d_rad: cosine coefficient a_7 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.002405775606233211"/>
    </ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="gait.series.theta_d.b[7]" valueReference="346" description="gait reference theta_d_rad: sine coefficient b_7 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.001973150790465116"/>
    </ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="gait.series.theta_d.a[8]" valueReference="347" description="gait reference theta_d_rad: cosine coefficient a_8 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-8.886510068208143e-19"/>
    </ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="gait.series.theta_d.b[8]" valueReference="348" description="gait reference theta_d_rad: sine coefficient b_8 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.1428192008946201e-18"/>
    </ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="gait.series.theta_d.a[9]" valueReference="349" description="gait reference theta_d_rad: cosine coefficient a_9 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0009848275751717776"/>
    </ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="gait.series.theta_d.b[9]" valueReference="350" description="gait reference theta_d_rad: sine coefficient b_9 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0009603954705610838"/>
    </ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="gait.series.theta_d.a[10]" valueReference="351" description="gait reference theta_d_rad: cosine coefficient a_10 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="6.781755496191219e-18"/>
    </ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="gait.series.theta_d.b[10]" valueReference="352" description="gait reference theta_d_rad: sine coefficient b_10 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-4.360092199237151e-18"/>
    </ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="gait.series.theta_d.a[11]" valueReference="353" description="gait reference theta_d_rad: cosine coefficient a_11 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.00019116848821384578"/>
    </ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="gait.series.theta_d.b[11]" valueReference="354" description="gait reference theta_d_rad: sine coefficient b_11 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-9.639628010872454e-5"/>
    </ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="gait.series.theta_d.a[12]" valueReference="355" description="gait reference theta_d_rad: cosine coefficient a_12 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="2.7042433744079095e-18"/>
    </ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="gait.series.theta_d.b[12]" valueReference="356" description="gait reference theta_d_rad: sine coefficient b_12 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-4.997255589336861e-18"/>
    </ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="gait.series.theta_d.a[13]" valueReference="357" description="gait reference theta_d_rad: cosine coefficient a_13 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-4.8491127121675545e-5"/>
    </ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="gait.series.theta_d.b[13]" valueReference="358" description="gait reference theta_d_rad: sine coefficient b_13 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="7.948750179556663e-5"/>
    </ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="gait.series.theta_d.a[14]" valueReference="359" description="gait reference theta_d_rad: cosine coefficient a_14 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="2.768401365781652e-19"/>
    </ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="gait.series.theta_d.b[14]" valueReference="360" description="gait reference theta_d_rad: sine coefficient b_14 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-4.022847151885273e-19"/>
    </ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="gait.series.theta_d.a[15]" valueReference="361" description="gait reference theta_d_rad: cosine coefficient a_15 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-5.2255162906820365e-5"/>
    </ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="gait.series.theta_d.b[15]" valueReference="362" description="gait reference theta_d_rad: sine coefficient b_15 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="2.2020802749801283e-5"/>
    </ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="gait.series.theta_d.a[16]" valueReference="363" description="gait reference theta_d_rad: cosine coefficient a_16 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-7.282321399708644e-19"/>
    </ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="gait.series.theta_d.b[16]" valueReference="364" description="gait reference theta_d_rad: sine coefficient b_16 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-3.2584602154118904e-18"/>
    </ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="gait.series.theta_d.a[17]" valueReference="365" description="gait reference theta_d_rad: cosine coefficient a_17 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.4852060083599142e-5"/>
    </ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="gait.series.theta_d.b[17]" valueReference="366" description="gait reference theta_d_rad: sine coefficient b_17 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="3.3402399653729645e-6"/>
    </ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="gait.series.theta_d.a[18]" valueReference="367" description="gait reference theta_d_rad: cosine coefficient a_18 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-4.624660849172401e-18"/>
    </ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="gait.series.theta_d.b[18]" valueReference="368" description="gait reference theta_d_rad: sine coefficient b_18 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="6.262496413836398e-19"/>
    </ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="gait.series.theta_d.a[19]" valueReference="369" description="gait reference theta_d_rad: cosine coefficient a_19 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.792140234206764e-5"/>
    </ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="gait.series.theta_d.b[19]" valueReference="370" description="gait reference theta_d_rad: sine coefficient b_19 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="5.156432333398731e-6"/>
    </ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="gait.series.theta_d.a[20]" valueReference="371" description="gait reference theta_d_rad: cosine coefficient a_20 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.0299749427861445e-18"/>
    </ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="gait.series.theta_d.b[20]" valueReference="372" description="gait reference theta_d_rad: sine coefficient b_20 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="2.8799838864696727e-19"/>
    </ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="gait.series.theta_d.a[21]" valueReference="373" description="gait reference theta_d_rad: cosine coefficient a_21 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-9.618845266758014e-6"/>
    </ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="gait.series.theta_d.b[21]" valueReference="374" description="gait reference theta_d_rad: sine coefficient b_21 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="5.672372032222934e-6"/>
    </ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="gait.series.theta_d.a[22]" valueReference="375" description="gait reference theta_d_rad: cosine coefficient a_22 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-9.5843972316635e-19"/>
    </ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="gait.series.theta_d.b[22]" valueReference="376" description="gait reference theta_d_rad: sine coefficient b_22 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-2.016154289231384e-18"/>
    </ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="gait.series.theta_d.a[23]" valueReference="377" description="gait reference theta_d_rad: cosine coefficient a_23 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-8.28868841833462e-7"/>
    </ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="gait.series.theta_d.b[23]" valueReference="378" description="gait reference theta_d_rad: sine coefficient b_23 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-6.37723215930138e-6"/>
    </ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="gait.series.theta_d.a[24]" valueReference="379" description="gait reference theta_d_rad: cosine coefficient a_24 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="2.215608987107475e-18"/>
    </ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="gait.series.theta_d.b[24]" valueReference="380" description="gait reference theta_d_rad: sine coefficient b_24 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-2.5759329400280684e-18"/>
    </ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="gait.series.phi_d.a0" valueReference="381" description="gait reference phi_d_rad: mean a0 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="-3.1363087417494244e-17"/>
    </ScalarVariable>
    <!-- index 383 -->
    <ScalarVariable name="gait.series.phi_d.a[1]" valueReference="382" description="gait reference phi_d_rad: cosine coefficient a_1 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-2.606992025250678e-18"/>
    </ScalarVariable>
    <!-- index 384 -->
    <ScalarVariable name="gait.series.phi_d.b[1]" valueReference="383" description="gait reference phi_d_rad: sine coefficient b_1 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-4.972628940788625e-19"/>
    </ScalarVariable>
    <!-- index 385 -->
    <ScalarVariable name="gait.series.phi_d.a[2]" valueReference="384" description="gait reference phi_d_rad: cosine coefficient a_2 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.014422633117158495"/>
    </ScalarVariable>
    <!-- index 386 -->
    <ScalarVariable name="gait.series.phi_d.b[2]" valueReference="385" description="gait reference phi_d_rad: sine coefficient b_2 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.007558460853872602"/>
    </ScalarVariable>
    <!-- index 387 -->
    <ScalarVariable name="gait.series.phi_d.a[3]" valueReference="386" description="gait reference phi_d_rad: cosine coefficient a_3 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="6.650144602515311e-19"/>
    </ScalarVariable>
    <!-- index 388 -->
    <ScalarVariable name="gait.series.phi_d.b[3]" valueReference="387" description="gait reference phi_d_rad: sine coefficient b_3 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.7439981437212905e-19"/>
    </ScalarVariable>
    <!-- index 389 -->
    <ScalarVariable name="gait.series.phi_d.a[4]" valueReference="388" description="gait reference phi_d_rad: cosine coefficient a_4 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.001823128201971727"/>
    </ScalarVariable>
    <!-- index 390 -->
    <ScalarVariable name="gait.series.phi_d.b[4]" valueReference="389" description="gait reference phi_d_rad: sine coefficient b_4 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.001171450078251643"/>
    </ScalarVariable>
    <!-- index 391 -->
    <ScalarVariable name="gait.series.phi_d.a[5]" valueReference="390" description="gait reference phi_d_rad: cosine coefficient a_5 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-2.4061347520163857e-18"/>
    </ScalarVariable>
    <!-- index 392 -->
    <ScalarVariable name="gait.series.phi_d.b[5]" valueReference="391" description="gait reference phi_d_rad: sine coefficient b_5 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-9.827292106883368e-19"/>
    </ScalarVariable>
    <!-- index 393 -->
    <ScalarVariable name="gait.series.phi_d.a[6]" valueReference="392" description="gait reference phi_d_rad: cosine coefficient a_6 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.00024008171291826745"/>
    </ScalarVariable>
    <!-- index 394 -->
    <ScalarVariable name="gait.series.phi_d.b[6]" valueReference="393" description="gait reference phi_d_rad: sine coefficient b_6 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-7.064690297401235e-5"/>
    </ScalarVariable>
    <!-- index 395 -->
    <ScalarVariable name="gait.series.phi_d.a[7]" valueReference="394" description="gait reference phi_d_rad: cosine coefficient a_7 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-8.3145533314835785e-19"/>
    </ScalarVariable>
    <!-- index 396 -->
    <ScalarVariable name="gait.series.phi_d.b[7]" valueReference="395" description="gait reference phi_d_rad: sine coefficient b_7 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.5733783616187012e-18"/>
    </ScalarVariable>
    <!-- index 397 -->
    <ScalarVariable name="gait.series.phi_d.a[8]" valueReference="396" description="gait reference phi_d_rad: cosine coefficient a_8 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0005541286868052494"/>
    </ScalarVariable>
    <!-- index 398 -->
    <ScalarVariable name="gait.series.phi_d.b[8]" valueReference="397" description="gait reference phi_d_rad: sine coefficient b_8 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0002621057919018933"/>
    </ScalarVariable>
    <!-- index 399 -->
    <ScalarVariable name="gait.series.phi_d.a[9]" valueReference="398" description="gait reference phi_d_rad: cosine coefficient a_9 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="6.677130875541388e-19"/>
    </ScalarVariable>
    <!-- index 400 -->
    <ScalarVariable name="gait.series.phi_d.b[9]" valueReference="399" description="gait reference phi_d_rad: sine coefficient b_9 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.79774444569964e-18"/>
    </ScalarVariable>
    <!-- index 401 -->
    <ScalarVariable name="gait.series.phi_d.a[10]" valueReference="400" description="gait reference phi_d_rad: cosine coefficient a_10 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.00016008397185529382"/>
    </ScalarVariable>
    <!-- index 402 -->
    <ScalarVariable name="gait.series.phi_d.b[10]" valueReference="401" description="gait reference phi_d_rad: sine coefficient b_10 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.700941909978749e-5"/>
    </ScalarVariable>
    <!-- index 403 -->
    <ScalarVariable name="gait.series.phi_d.a[11]" valueReference="402" description="gait reference phi_d_rad: cosine coefficient a_11 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.4635198444464284e-18"/>
    </ScalarVariable>
    <!-- index 404 -->
    <ScalarVariable name="gait.series.phi_d.b[11]" valueReference="403" description="gait reference phi_d_rad: sine coefficient b_11 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-7.27124891095678e-19"/>
    </ScalarVariable>
    <!-- index 405 -->
    <ScalarVariable name="gait.series.phi_d.a[12]" valueReference="404" description="gait reference phi_d_rad: cosine coefficient a_12 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-2.3530553048791598e-5"/>
    </ScalarVariable>
    <!-- index 406 -->
    <ScalarVariable name="gait.series.phi_d.b[12]" valueReference="405" description="gait reference phi_d_rad: sine coefficient b_12 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-3.301154109032889e-5"/>
    </ScalarVariable>
    <!-- index 407 -->
    <ScalarVariable name="gait.series.phi_d.a[13]" valueReference="406" description="gait reference phi_d_rad: cosine coefficient a_13 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.1516473866500595e-18"/>
    </ScalarVariable>
    <!-- index 408 -->
    <ScalarVariable name="gait.series.phi_d.b[13]" valueReference="407" description="gait reference phi_d_rad: sine coefficient b_13 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-2.1387401380215627e-19"/>
    </ScalarVariable>
    <!-- index 409 -->
    <ScalarVariable name="gait.series.phi_d.a[14]" valueReference="408" description="gait reference phi_d_rad: cosine coefficient a_14 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="4.75191398803147e-6"/>
    </ScalarVariable>
    <!-- index 410 -->
    <ScalarVariable name="gait.series.phi_d.b[14]" valueReference="409" description="gait reference phi_d_rad: sine coefficient b_14 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="4.874185162091123e-6"/>
    </ScalarVariable>
    <!-- index 411 -->
    <ScalarVariable name="gait.series.phi_d.a[15]" valueReference="410" description="gait reference phi_d_rad: cosine coefficient a_15 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-5.920621776086967e-19"/>
    </ScalarVariable>
    <!-- index 412 -->
    <ScalarVariable name="gait.series.phi_d.b[15]" valueReference="411" description="gait reference phi_d_rad: sine coefficient b_15 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.2764121088179915e-18"/>
    </ScalarVariable>
    <!-- index 413 -->
    <ScalarVariable name="gait.series.phi_d.a[16]" valueReference="412" description="gait reference phi_d_rad: cosine coefficient a_16 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-2.2570437396318227e-5"/>
    </ScalarVariable>
    <!-- index 414 -->
    <ScalarVariable name="gait.series.phi_d.b[16]" valueReference="413" description="gait reference phi_d_rad: sine coefficient b_16 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-5.4700164593307975e-6"/>
    </ScalarVariable>
    <!-- index 415 -->
    <ScalarVariable name="gait.series.phi_d.a[17]" valueReference="414" description="gait reference phi_d_rad: cosine coefficient a_17 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.2669324165702836e-19"/>
    </ScalarVariable>
    <!-- index 416 -->
    <ScalarVariable name="gait.series.phi_d.b[17]" valueReference="415" description="gait reference phi_d_rad: sine coefficient b_17 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.0937428340310634e-18"/>
    </ScalarVariable>
    <!-- index 417 -->
    <ScalarVariable name="gait.series.phi_d.a[18]" valueReference="416" description="gait reference phi_d_rad: cosine coefficient a_18 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="2.1256849805681833e-6"/>
    </ScalarVariable>
    <!-- index 418 -->
    <ScalarVariable name="gait.series.phi_d.b[18]" valueReference="417" description="gait reference phi_d_rad: sine coefficient b_18 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.0635816075891556e-5"/>
    </ScalarVariable>
    <!-- index 419 -->
    <ScalarVariable name="gait.series.phi_d.a[19]" valueReference="418" description="gait reference phi_d_rad: cosine coefficient a_19 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.4272398294992976e-18"/>
    </ScalarVariable>
    <!-- index 420 -->
    <ScalarVariable name="gait.series.phi_d.b[19]" valueReference="419" description="gait reference phi_d_rad: sine coefficient b_19 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.1107785153917396e-18"/>
    </ScalarVariable>
    <!-- index 421 -->
    <ScalarVariable name="gait.series.phi_d.a[20]" valueReference="420" description="gait reference phi_d_rad: cosine coefficient a_20 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="2.7730740300638025e-6"/>
    </ScalarVariable>
    <!-- index 422 -->
    <ScalarVariable name="gait.series.phi_d.b[20]" valueReference="421" description="gait reference phi_d_rad: sine coefficient b_20 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.0369792067025089e-5"/>
    </ScalarVariable>
    <!-- index 423 -->
    <ScalarVariable name="gait.series.phi_d.a[21]" valueReference="422" description="gait reference phi_d_rad: cosine coefficient a_21 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-5.186954259652876e-19"/>
    </ScalarVariable>
    <!-- index 424 -->
    <ScalarVariable name="gait.series.phi_d.b[21]" valueReference="423" description="gait reference phi_d_rad: sine coefficient b_21 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-6.091294842374996e-19"/>
    </ScalarVariable>
    <!-- index 425 -->
    <ScalarVariable name="gait.series.phi_d.a[22]" valueReference="424" description="gait reference phi_d_rad: cosine coefficient a_22 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-7.16657774818735e-7"/>
    </ScalarVariable>
    <!-- index 426 -->
    <ScalarVariable name="gait.series.phi_d.b[22]" valueReference="425" description="gait reference phi_d_rad: sine coefficient b_22 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-6.317991936572741e-6"/>
    </ScalarVariable>
    <!-- index 427 -->
    <ScalarVariable name="gait.series.phi_d.a[23]" valueReference="426" description="gait reference phi_d_rad: cosine coefficient a_23 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.372813092531796e-19"/>
    </ScalarVariable>
    <!-- index 428 -->
    <ScalarVariable name="gait.series.phi_d.b[23]" valueReference="427" description="gait reference phi_d_rad: sine coefficient b_23 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-5.771738204999555e-19"/>
    </ScalarVariable>
    <!-- index 429 -->
    <ScalarVariable name="gait.series.phi_d.a[24]" valueReference="428" description="gait reference phi_d_rad: cosine coefficient a_24 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-4.815384188697791e-6"/>
    </ScalarVariable>
    <!-- index 430 -->
    <ScalarVariable name="gait.series.phi_d.b[24]" valueReference="429" description="gait reference phi_d_rad: sine coefficient b_24 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-7.854556805819952e-6"/>
    </ScalarVariable>
    <!-- index 431 -->
    <ScalarVariable name="gait.series.hip_flexion.a0" valueReference="430" description="gait reference hip_flexion_rad: mean a0 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.056026639785344855"/>
    </ScalarVariable>
    <!-- index 432 -->
    <ScalarVariable name="gait.series.hip_flexion.a[1]" valueReference="431" description="gait reference hip_flexion_rad: cosine coefficient a_1 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.25936898958126203"/>
    </ScalarVariable>
    <!-- index 433 -->
    <ScalarVariable name="gait.series.hip_flexion.b[1]" valueReference="432" description="gait reference hip_flexion_rad: sine coefficient b_1 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.05934826988162473"/>
    </ScalarVariable>
    <!-- index 434 -->
    <ScalarVariable name="gait.series.hip_flexion.a[2]" valueReference="433" description="gait reference hip_flexion_rad: cosine coefficient a_2 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.026979495405554582"/>
    </ScalarVariable>
    <!-- index 435 -->
    <ScalarVariable name="gait.series.hip_flexion.b[2]" valueReference="434" description="gait reference hip_flexion_rad: sine coefficient b_2 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.05389243005568253"/>
    </ScalarVariable>
    <!-- index 436 -->
    <ScalarVariable name="gait.series.hip_flexion.a[3]" valueReference="435" description="gait reference hip_flexion_rad: cosine coefficient a_3 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.011381647775598391"/>
    </ScalarVariable>
    <!-- index 437 -->
    <ScalarVariable name="gait.series.hip_flexion.b[3]" valueReference="436" description="gait reference hip_flexion_rad: sine coefficient b_3 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.026383322647539585"/>
    </ScalarVariable>
    <!-- index 438 -->
    <ScalarVariable name="gait.series.hip_flexion.a[4]" valueReference="437" description="gait reference hip_flexion_rad: cosine coefficient a_4 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.002373574955289471"/>
    </ScalarVariable>
    <!-- index 439 -->
    <ScalarVariable name="gait.series.hip_flexion.b[4]" valueReference="438" description="gait reference hip_flexion_rad: sine coefficient b_4 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0032156588985784323"/>
    </ScalarVariable>
    <!-- index 440 -->
    <ScalarVariable name="gait.series.hip_flexion.a[5]" valueReference="439" description="gait reference hip_flexion_rad: cosine coefficient a_5 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.006637290552111268"/>
    </ScalarVariable>
    <!-- index 441 -->
    <ScalarVariable name="gait.series.hip_flexion.b[5]" valueReference="440" description="gait reference hip_flexion_rad: sine coefficient b_5 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00023465124116405653"/>
    </ScalarVariable>
    <!-- index 442 -->
    <ScalarVariable name="gait.series.hip_flexion.a[6]" valueReference="441" description="gait reference hip_flexion_rad: cosine coefficient a_6 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0006742633552851438"/>
    </ScalarVariable>
    <!-- index 443 -->
    <ScalarVariable name="gait.series.hip_flexion.b[6]" valueReference="442" description="gait reference hip_flexion_rad: sine coefficient b_6 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0019910869382881416"/>
    </ScalarVariable>
    <!-- index 444 -->
    <ScalarVariable name="gait.series.hip_flexion.a[7]" valueReference="443" description="gait reference hip_flexion_rad: cosine coefficient a_7 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.000734181413531016"/>
    </ScalarVariable>
    <!-- index 445 -->
    <ScalarVariable name="gait.series.hip_flexion.b[7]" valueReference="444" description="gait reference hip_flexion_rad: sine coefficient b_7 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0022473476948961044"/>
    </ScalarVariable>
    <!-- index 446 -->
    <ScalarVariable name="gait.series.hip_flexion.a[8]" valueReference="445" description="gait reference hip_flexion_rad: cosine coefficient a_8 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-6.844485509345116e-5"/>
    </ScalarVariable>
    <!-- index 447 -->
    <ScalarVariable name="gait.series.hip_flexion.b[8]" valueReference="446" description="gait reference hip_flexion_rad: sine coefficient b_8 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0012457239596856177"/>
    </ScalarVariable>
    <!-- index 448 -->
    <ScalarVariable name="gait.series.hip_flexion.a[9]" valueReference="447" description="gait reference hip_flexion_rad: cosine coefficient a_9 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0015714334176300145"/>
    </ScalarVariable>
    <!-- index 449 -->
    <ScalarVariable name="gait.series.hip_flexion.b[9]" valueReference="448" description="gait reference hip_flexion_rad: sine coefficient b_9 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0010377839034462362"/>
    </ScalarVariable>
    <!-- index 450 -->
    <ScalarVariable name="gait.series.hip_flexion.a[10]" valueReference="449" description="gait reference hip_flexion_rad: cosine coefficient a_10 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0012914524915978122"/>
    </ScalarVariable>
    <!-- index 451 -->
    <ScalarVariable name="gait.series.hip_flexion.b[10]" valueReference="450" description="gait reference hip_flexion_rad: sine coefficient b_10 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0003451236404534814"/>
    </ScalarVariable>
    <!-- index 452 -->
    <ScalarVariable name="gait.series.hip_flexion.a[11]" valueReference="451" description="gait reference hip_flexion_rad: cosine coefficient a_11 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0009618306355485397"/>
    </ScalarVariable>
    <!-- index 453 -->
    <ScalarVariable name="gait.series.hip_flexion.b[11]" valueReference="452" description="gait reference hip_flexion_rad: sine coefficient b_11 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00021312299025404182"/>
    </ScalarVariable>
    <!-- index 454 -->
    <ScalarVariable name="gait.series.hip_flexion.a[12]" valueReference="453" description="gait reference hip_flexion_rad: cosine coefficient a_12 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0005690069429590711"/>
    </ScalarVariable>
    <!-- index 455 -->
    <ScalarVariable name="gait.series.hip_flexion.b[12]" valueReference="454" description="gait reference hip_flexion_rad: sine coefficient b_12 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00034300801083001766"/>
    </ScalarVariable>
    <!-- index 456 -->
    <ScalarVariable name="gait.series.hip_flexion.a[13]" valueReference="455" description="gait reference hip_flexion_rad: cosine coefficient a_13 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00026536135792049504"/>
    </ScalarVariable>
    <!-- index 457 -->
    <ScalarVariable name="gait.series.hip_flexion.b[13]" valueReference="456" description="gait reference hip_flexion_rad: sine coefficient b_13 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0003070817048371533"/>
    </ScalarVariable>
    <!-- index 458 -->
    <ScalarVariable name="gait.series.hip_flexion.a[14]" valueReference="457" description="gait reference hip_flexion_rad: cosine coefficient a_14 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00016475771977234684"/>
    </ScalarVariable>
    <!-- index 459 -->
    <ScalarVariable name="gait.series.hip_flexion.b[14]" valueReference="458" description="gait reference hip_flexion_rad: sine coefficient b_14 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00023021562154632594"/>
    </ScalarVariable>
    <!-- index 460 -->
    <ScalarVariable name="gait.series.hip_flexion.a[15]" valueReference="459" description="gait reference hip_flexion_rad: cosine coefficient a_15 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00013043391192735167"/>
    </ScalarVariable>
    <!-- index 461 -->
    <ScalarVariable name="gait.series.hip_flexion.b[15]" valueReference="460" description="gait reference hip_flexion_rad: sine coefficient b_15 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.000203904422473803"/>
    </ScalarVariable>
    <!-- index 462 -->
    <ScalarVariable name="gait.series.hip_flexion.a[16]" valueReference="461" description="gait reference hip_flexion_rad: cosine coefficient a_16 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="5.484091680740611e-5"/>
    </ScalarVariable>
    <!-- index 463 -->
    <ScalarVariable name="gait.series.hip_flexion.b[16]" valueReference="462" description="gait reference hip_flexion_rad: sine coefficient b_16 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0001787874041675292"/>
    </ScalarVariable>
    <!-- index 464 -->
    <ScalarVariable name="gait.series.hip_flexion.a[17]" valueReference="463" description="gait reference hip_flexion_rad: cosine coefficient a_17 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-5.609318770622477e-6"/>
    </ScalarVariable>
    <!-- index 465 -->
    <ScalarVariable name="gait.series.hip_flexion.b[17]" valueReference="464" description="gait reference hip_flexion_rad: sine coefficient b_17 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00015446332614800007"/>
    </ScalarVariable>
    <!-- index 466 -->
    <ScalarVariable name="gait.series.hip_flexion.a[18]" valueReference="465" description="gait reference hip_flexion_rad: cosine coefficient a_18 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-3.939741825169573e-5"/>
    </ScalarVariable>
    <!-- index 467 -->
    <ScalarVariable name="gait.series.hip_flexion.b[18]" valueReference="466" description="gait reference hip_flexion_rad: sine coefficient b_18 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00011475780555324688"/>
    </ScalarVariable>
    <!-- index 468 -->
    <ScalarVariable name="gait.series.hip_flexion.a[19]" valueReference="467" description="gait reference hip_flexion_rad: cosine coefficient a_19 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-3.712199134317295e-5"/>
    </ScalarVariable>
    <!-- index 469 -->
    <ScalarVariable name="gait.series.hip_flexion.b[19]" valueReference="468" description="gait reference hip_flexion_rad: sine coefficient b_19 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="6.527517325578816e-5"/>
    </ScalarVariable>
    <!-- index 470 -->
    <ScalarVariable name="gait.series.hip_flexion.a[20]" valueReference="469" description="gait reference hip_flexion_rad: cosine coefficient a_20 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-3.935548455531718e-5"/>
    </ScalarVariable>
    <!-- index 471 -->
    <ScalarVariable name="gait.series.hip_flexion.b[20]" valueReference="470" description="gait reference hip_flexion_rad: sine coefficient b_20 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="3.72760830225391e-5"/>
    </ScalarVariable>
    <!-- index 472 -->
    <ScalarVariable name="gait.series.hip_flexion.a[21]" valueReference="471" description="gait reference hip_flexion_rad: cosine coefficient a_21 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-2.6471621063943933e-5"/>
    </ScalarVariable>
    <!-- index 473 -->
    <ScalarVariable name="gait.series.hip_flexion.b[21]" valueReference="472" description="gait reference hip_flexion_rad: sine coefficient b_21 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="2.3524695561813096e-5"/>
    </ScalarVariable>
    <!-- index 474 -->
    <ScalarVariable name="gait.series.hip_flexion.a[22]" valueReference="473" description="gait reference hip_flexion_rad: cosine coefficient a_22 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-2.16245683810746e-5"/>
    </ScalarVariable>
    <!-- index 475 -->
    <ScalarVariable name="gait.series.hip_flexion.b[22]" valueReference="474" description="gait reference hip_flexion_rad: sine coefficient b_22 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.4198580529019525e-5"/>
    </ScalarVariable>
    <!-- index 476 -->
    <ScalarVariable name="gait.series.hip_flexion.a[23]" valueReference="475" description="gait reference hip_flexion_rad: cosine coefficient a_23 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.966106291486623e-5"/>
    </ScalarVariable>
    <!-- index 477 -->
    <ScalarVariable name="gait.series.hip_flexion.b[23]" valueReference="476" description="gait reference hip_flexion_rad: sine coefficient b_23 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="9.016218144148109e-6"/>
    </ScalarVariable>
    <!-- index 478 -->
    <ScalarVariable name="gait.series.hip_flexion.a[24]" valueReference="477" description="gait reference hip_flexion_rad: cosine coefficient a_24 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-8.430547739130698e-6"/>
    </ScalarVariable>
    <!-- index 479 -->
    <ScalarVariable name="gait.series.hip_flexion.b[24]" valueReference="478" description="gait reference hip_flexion_rad: sine coefficient b_24 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="2.4356420499997483e-6"/>
    </ScalarVariable>
    <!-- index 480 -->
    <ScalarVariable name="gait.series.hip_adduction.a0" valueReference="479" description="gait reference hip_adduction_rad: mean a0 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="-0.016619897802116014"/>
    </ScalarVariable>
    <!-- index 481 -->
    <ScalarVariable name="gait.series.hip_adduction.a[1]" valueReference="480" description="gait reference hip_adduction_rad: cosine coefficient a_1 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.009692634150171929"/>
    </ScalarVariable>
    <!-- index 482 -->
    <ScalarVariable name="gait.series.hip_adduction.b[1]" valueReference="481" description="gait reference hip_adduction_rad: sine coefficient b_1 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.07617198142230806"/>
    </ScalarVariable>
    <!-- index 483 -->
    <ScalarVariable name="gait.series.hip_adduction.a[2]" valueReference="482" description="gait reference hip_adduction_rad: cosine coefficient a_2 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.007386893494557853"/>
    </ScalarVariable>
    <!-- index 484 -->
    <ScalarVariable name="gait.series.hip_adduction.b[2]" valueReference="483" description="gait reference hip_adduction_rad: sine coefficient b_2 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.00769729659422539"/>
    </ScalarVariable>
    <!-- index 485 -->
    <ScalarVariable name="gait.series.hip_adduction.a[3]" valueReference="484" description="gait reference hip_adduction_rad: cosine coefficient a_3 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.02126393306796015"/>
    </ScalarVariable>
    <!-- index 486 -->
    <ScalarVariable name="gait.series.hip_adduction.b[3]" valueReference="485" description="gait reference hip_adduction_rad: sine coefficient b_3 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.004845899685266775"/>
    </ScalarVariable>
    <!-- index 487 -->
    <ScalarVariable name="gait.series.hip_adduction.a[4]" valueReference="486" description="gait reference hip_adduction_rad: cosine coefficient a_4 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.00275113956427127"/>
    </ScalarVariable>
    <!-- index 488 -->
    <ScalarVariable name="gait.series.hip_adduction.b[4]" valueReference="487" description="gait reference hip_adduction_rad: sine coefficient b_4 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.004197380307827842"/>
    </ScalarVariable>
    <!-- index 489 -->
    <ScalarVariable name="gait.series.hip_adduction.a[5]" valueReference="488" description="gait reference hip_adduction_rad: cosine coefficient a_5 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0007576136166394583"/>
    </ScalarVariable>
    <!-- index 490 -->
    <ScalarVariable name="gait.series.hip_adduction.b[5]" valueReference="489" description="gait reference hip_adduction_rad: sine coefficient b_5 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00029100955511524214"/>
    </ScalarVariable>
    <!-- index 491 -->
    <ScalarVariable name="gait.series.hip_adduction.a[6]" valueReference="490" description="gait reference hip_adduction_rad: cosine coefficient a_6 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0013737316248797833"/>
    </ScalarVariable>
    <!-- index 492 -->
    <ScalarVariable name="gait.series.hip_adduction.b[6]" valueReference="491" description="gait reference hip_adduction_rad: sine coefficient b_6 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0013510110774548813"/>
    </ScalarVariable>
    <!-- index 493 -->
    <ScalarVariable name="gait.series.hip_adduction.a[7]" valueReference="492" description="gait reference hip_adduction_rad: cosine coefficient a_7 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.002070190379274634"/>
    </ScalarVariable>
    <!-- index 494 -->
    <ScalarVariable name="gait.series.hip_adduction.b[7]" valueReference="493" description="gait reference hip_adduction_rad: sine coefficient b_7 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0018141469247953028"/>
    </ScalarVariable>
    <!-- index 495 -->
    <ScalarVariable name="gait.series.hip_adduction.a[8]" valueReference="494" description="gait reference hip_adduction_rad: cosine coefficient a_8 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00020368680908668915"/>
    </ScalarVariable>
    <!-- index 496 -->
    <ScalarVariable name="gait.series.hip_adduction.b[8]" valueReference="495" description="gait reference hip_adduction_rad: sine coefficient b_8 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0006322236570411624"/>
    </ScalarVariable>
    <!-- index 497 -->
    <ScalarVariable name="gait.series.hip_adduction.a[9]" valueReference="496" description="gait reference hip_adduction_rad: cosine coefficient a_9 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0010268318708644248"/>
    </ScalarVariable>
    <!-- index 498 -->
    <ScalarVariable name="gait.series.hip_adduction.b[9]" valueReference="497" description="gait reference hip_adduction_rad: sine coefficient b_9 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0005936513067592421"/>
    </ScalarVariable>
    <!-- index 499 -->
    <ScalarVariable name="gait.series.hip_adduction.a[10]" valueReference="498" description="gait reference hip_adduction_rad: cosine coefficient a_10 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00041206330795547503"/>
    </ScalarVariable>
    <!-- index 500 -->
    <ScalarVariable name="gait.series.hip_adduction.b[10]" valueReference="499" description="gait reference hip_adduction_rad: sine coefficient b_10 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00021124201511225554"/>
    </ScalarVariable>
    <!-- index 501 -->
    <ScalarVariable name="gait.series.hip_adduction.a[11]" valueReference="500" description="gait reference hip_adduction_rad: cosine coefficient a_11 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00022258498633569127"/>
    </ScalarVariable>
    <!-- index 502 -->
    <ScalarVariable name="gait.series.hip_adduction.b[11]" valueReference="501" description="gait reference hip_adduction_rad: sine coefficient b_11 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0003716144582394269"/>
    </ScalarVariable>
    <!-- index 503 -->
    <ScalarVariable name="gait.series.hip_adduction.a[12]" valueReference="502" description="gait reference hip_adduction_rad: cosine coefficient a_12 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-4.8756617673260675e-5"/>
    </ScalarVariable>
    <!-- index 504 -->
    <ScalarVariable name="gait.series.hip_adduction.b[12]" valueReference="503" description="gait reference hip_adduction_rad: sine coefficient b_12 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00026693390198829575"/>
    </ScalarVariable>
    <!-- index 505 -->
    <ScalarVariable name="gait.series.hip_adduction.a[13]" valueReference="504" description="gait reference hip_adduction_rad: cosine coefficient a_13 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="6.63679768211085e-6"/>
    </ScalarVariable>
    <!-- index 506 -->
    <ScalarVariable name="gait.series.hip_adduction.b[13]" valueReference="505" description="gait reference hip_adduction_rad: sine coefficient b_13 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="7.854844509230442e-5"/>
    </ScalarVariable>
    <!-- index 507 -->
    <ScalarVariable name="gait.series.hip_adduction.a[14]" valueReference="506" description="gait reference hip_adduction_rad: cosine coefficient a_14 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-5.582612957391179e-5"/>
    </ScalarVariable>
    <!-- index 508 -->
    <ScalarVariable name="gait.series.hip_adduction.b[14]" valueReference="507" description="gait reference hip_adduction_rad: sine coefficient b_14 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="5.191430039098796e-5"/>
    </ScalarVariable>
    <!-- index 509 -->
    <ScalarVariable name="gait.series.hip_adduction.a[15]" valueReference="508" description="gait reference hip_adduction_rad: cosine coefficient a_15 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-3.8792672942375025e-5"/>
    </ScalarVariable>
    <!-- index 510 -->
    <ScalarVariable name="gait.series.hip_adduction.b[15]" valueReference="509" description="gait reference hip_adduction_rad: sine coefficient b_15 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.5019382510604262e-5"/>
    </ScalarVariable>
    <!-- index 511 -->
    <ScalarVariable name="gait.series.hip_adduction.a[16]" valueReference="510" description="gait reference hip_adduction_rad: cosine coefficient a_16 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-5.576440875623941e-5"/>
    </ScalarVariable>
    <!-- index 512 -->
    <ScalarVariable name="gait.series.hip_adduction.b[16]" valueReference="511" description="gait reference hip_adduction_rad: sine coefficient b_16 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-5.990313628864691e-6"/>
    </ScalarVariable>
    <!-- index 513 -->
    <ScalarVariable name="gait.series.hip_adduction.a[17]" valueReference="512" description="gait reference hip_adduction_rad: cosine coefficient a_17 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-3.817414077944642e-5"/>
    </ScalarVariable>
    <!-- index 514 -->
    <ScalarVariable name="gait.series.hip_adduction.b[17]" valueReference="513" description="gait reference hip_adduction_rad: sine coefficient b_17 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-7.028797460630244e-6"/>
    </ScalarVariable>
    <!-- index 515 -->
    <ScalarVariable name="gait.series.hip_adduction.a[18]" valueReference="514" description="gait reference hip_adduction_rad: cosine coefficient a_18 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-3.833438854335148e-5"/>
    </ScalarVariable>
    <!-- index 516 -->
    <ScalarVariable name="gait.series.hip_adduction.b[18]" valueReference="515" description="gait reference hip_adduction_rad: sine coefficient b_18 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.5594889791490112e-5"/>
    </ScalarVariable>
    <!-- index 517 -->
    <ScalarVariable name="gait.series.hip_adduction.a[19]" valueReference="516" description="gait reference hip_adduction_rad: cosine coefficient a_19 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.7699869605610473e-5"/>
    </ScalarVariable>
    <!-- index 518 -->
    <ScalarVariable name="gait.series.hip_adduction.b[19]" valueReference="517" description="gait reference hip_adduction_rad: sine coefficient b_19 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.927749193744214e-5"/>
    </ScalarVariable>
    <!-- index 519 -->
    <ScalarVariable name="gait.series.hip_adduction.a[20]" valueReference="518" description="gait reference hip_adduction_rad: cosine coefficient a_20 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-2.1377716232056864e-5"/>
    </ScalarVariable>
    <!-- index 520 -->
    <ScalarVariable name="gait.series.hip_adduction.b[20]" valueReference="519" description="gait reference hip_adduction_rad: sine coefficient b_20 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-2.5790607941383384e-5"/>
    </ScalarVariable>
    <!-- index 521 -->
    <ScalarVariable name="gait.series.hip_adduction.a[21]" valueReference="520" description="gait reference hip_adduction_rad: cosine coefficient a_21 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.0832060503652363e-5"/>
    </ScalarVariable>
    <!-- index 522 -->
    <ScalarVariable name="gait.series.hip_adduction.b[21]" valueReference="521" description="gait reference hip_adduction_rad: sine coefficient b_21 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-2.6781142122139493e-5"/>
    </ScalarVariable>
    <!-- index 523 -->
    <ScalarVariable name="gait.series.hip_adduction.a[22]" valueReference="522" description="gait reference hip_adduction_rad: cosine coefficient a_22 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.3373315774677073e-5"/>
    </ScalarVariable>
    <!-- index 524 -->
    <ScalarVariable name="gait.series.hip_adduction.b[22]" valueReference="523" description="gait reference hip_adduction_rad: sine coefficient b_22 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.5420805567806358e-5"/>
    </ScalarVariable>
    <!-- index 525 -->
    <ScalarVariable name="gait.series.hip_adduction.a[23]" valueReference="524" description="gait reference hip_adduction_rad: cosine coefficient a_23 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-7.3770125394728465e-6"/>
    </ScalarVariable>
    <!-- index 526 -->
    <ScalarVariable name="gait.series.hip_adduction.b[23]" valueReference="525" description="gait reference hip_adduction_rad: sine coefficient b_23 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.6340370220098115e-5"/>
    </ScalarVariable>
    <!-- index 527 -->
    <ScalarVariable name="gait.series.hip_adduction.a[24]" valueReference="526" description="gait reference hip_adduction_rad: cosine coefficient a_24 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.390924942616233e-5"/>
    </ScalarVariable>
    <!-- index 528 -->
    <ScalarVariable name="gait.series.hip_adduction.b[24]" valueReference="527" description="gait reference hip_adduction_rad: sine coefficient b_24 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.2280933164186347e-5"/>
    </ScalarVariable>
    <!-- index 529 -->
    <ScalarVariable name="gait.series.knee_flexion.a0" valueReference="528" description="gait reference knee_flexion_rad: mean a0 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.273594148351202"/>
    </ScalarVariable>
    <!-- index 530 -->
    <ScalarVariable name="gait.series.knee_flexion.a[1]" valueReference="529" description="gait reference knee_flexion_rad: cosine coefficient a_1 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.018952036036742725"/>
    </ScalarVariable>
    <!-- index 531 -->
    <ScalarVariable name="gait.series.knee_flexion.b[1]" valueReference="530" description="gait reference knee_flexion_rad: sine coefficient b_1 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.36825036355093865"/>
    </ScalarVariable>
    <!-- index 532 -->
    <ScalarVariable name="gait.series.knee_flexion.a[2]" valueReference="531" description="gait reference knee_flexion_rad: cosine coefficient a_2 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.2390554172706286"/>
    </ScalarVariable>
    <!-- index 533 -->
    <ScalarVariable name="gait.series.knee_flexion.b[2]" valueReference="532" description="gait reference knee_flexion_rad: sine coefficient b_2 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.012527105632548259"/>
    </ScalarVariable>
    <!-- index 534 -->
    <ScalarVariable name="gait.series.knee_flexion.a[3]" valueReference="533" description="gait reference knee_flexion_rad: cosine coefficient a_3 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.01601351554990729"/>
    </ScalarVariable>
    <!-- index 535 -->
    <ScalarVariable name="gait.series.knee_flexion.b[3]" valueReference="534" description="gait reference knee_flexion_rad: sine coefficient b_3 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.09951618951684323"/>
    </ScalarVariable>
    <!-- index 536 -->
    <ScalarVariable name="gait.series.knee_flexion.a[4]" valueReference="535" description="gait reference knee_flexion_rad: cosine coefficient a_4 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.008584084794234618"/>
    </ScalarVariable>
    <!-- index 537 -->
    <ScalarVariable name="gait.series.knee_flexion.b[4]" valueReference="536" description="gait reference knee_flexion_rad: sine coefficient b_4 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.003342211842500755"/>
    </ScalarVariable>
    <!-- index 538 -->
    <ScalarVariable name="gait.series.knee_flexion.a[5]" valueReference="537" description="gait reference knee_flexion_rad: cosine coefficient a_5 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.013710433771379255"/>
    </ScalarVariable>
    <!-- index 539 -->
    <ScalarVariable name="gait.series.knee_flexion.b[5]" valueReference="538" description="gait reference knee_flexion_rad: sine coefficient b_5 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.005808021753451393"/>
    </ScalarVariable>
    <!-- index 540 -->
    <ScalarVariable name="gait.series.knee_flexion.a[6]" valueReference="539" description="gait reference knee_flexion_rad: cosine coefficient a_6 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.001808936064987109"/>
    </ScalarVariable>
    <!-- index 541 -->
    <ScalarVariable name="gait.series.knee_flexion.b[6]" valueReference="540" description="gait reference knee_flexion_rad: sine coefficient b_6 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.008306717897768257"/>
    </ScalarVariable>
    <!-- index 542 -->
    <ScalarVariable name="gait.series.knee_flexion.a[7]" valueReference="541" description="gait reference knee_flexion_rad: cosine coefficient a_7 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0016020101937375463"/>
    </ScalarVariable>
    <!-- index 543 -->
    <ScalarVariable name="gait.series.knee_flexion.b[7]" valueReference="542" description="gait reference knee_flexion_rad: sine coefficient b_7 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0005882491775655479"/>
    </ScalarVariable>
    <!-- index 544 -->
    <ScalarVariable name="gait.series.knee_flexion.a[8]" valueReference="543" description="gait reference knee_flexion_rad: cosine coefficient a_8 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.002630699646615128"/>
    </ScalarVariable>
    <!-- index 545 -->
    <ScalarVariable name="gait.series.knee_flexion.b[8]" valueReference="544" description="gait reference knee_flexion_rad: sine coefficient b_8 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.00011882818711399178"/>
    </ScalarVariable>
    <!-- index 546 -->
    <ScalarVariable name="gait.series.knee_flexion.a[9]" valueReference="545" description="gait reference knee_flexion_rad: cosine coefficient a_9 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0034050406518115277"/>
    </ScalarVariable>
    <!-- index 547 -->
    <ScalarVariable name="gait.series.knee_flexion.b[9]" valueReference="546" description="gait reference knee_flexion_rad: sine coefficient b_9 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0002655353753462528"/>
    </ScalarVariable>
    <!-- index 548 -->
    <ScalarVariable name="gait.series.knee_flexion.a[10]" valueReference="547" description="gait reference knee_flexion_rad: cosine coefficient a_10 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0030596342229765737"/>
    </ScalarVariable>
    <!-- index 549 -->
    <ScalarVariable name="gait.series.knee_flexion.b[10]" valueReference="548" description="gait reference knee_flexion_rad: sine coefficient b_10 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0005494539166609508"/>
    </ScalarVariable>
    <!-- index 550 -->
    <ScalarVariable name="gait.series.knee_flexion.a[11]" valueReference="549" description="gait reference knee_flexion_rad: cosine coefficient a_11 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0022872987495453"/>
    </ScalarVariable>
    <!-- index 551 -->
    <ScalarVariable name="gait.series.knee_flexion.b[11]" valueReference="550" description="gait reference knee_flexion_rad: sine coefficient b_11 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0008737029546574329"/>
    </ScalarVariable>
    <!-- index 552 -->
    <ScalarVariable name="gait.series.knee_flexion.a[12]" valueReference="551" description="gait reference knee_flexion_rad: cosine coefficient a_12 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0013688606656408631"/>
    </ScalarVariable>
    <!-- index 553 -->
    <ScalarVariable name="gait.series.knee_flexion.b[12]" valueReference="552" description="gait reference knee_flexion_rad: sine coefficient b_12 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0011708027940443868"/>
    </ScalarVariable>
    <!-- index 554 -->
    <ScalarVariable name="gait.series.knee_flexion.a[13]" valueReference="553" description="gait reference knee_flexion_rad: cosine coefficient a_13 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0009423732464398131"/>
    </ScalarVariable>
    <!-- index 555 -->
    <ScalarVariable name="gait.series.knee_flexion.b[13]" valueReference="554" description="gait reference knee_flexion_rad: sine coefficient b_13 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0010011915873353685"/>
    </ScalarVariable>
    <!-- index 556 -->
    <ScalarVariable name="gait.series.knee_flexion.a[14]" valueReference="555" description="gait reference knee_flexion_rad: cosine coefficient a_14 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0006390679154395633"/>
    </ScalarVariable>
    <!-- index 557 -->
    <ScalarVariable name="gait.series.knee_flexion.b[14]" valueReference="556" description="gait reference knee_flexion_rad: sine coefficient b_14 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0007650019417031282"/>
    </ScalarVariable>
    <!-- index 558 -->
    <ScalarVariable name="gait.series.knee_flexion.a[15]" valueReference="557" description="gait reference knee_flexion_rad: cosine coefficient a_15 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00046248805659432834"/>
    </ScalarVariable>
    <!-- index 559 -->
    <ScalarVariable name="gait.series.knee_flexion.b[15]" valueReference="558" description="gait reference knee_flexion_rad: sine coefficient b_15 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0007149067685368382"/>
    </ScalarVariable>
    <!-- index 560 -->
    <ScalarVariable name="gait.series.knee_flexion.a[16]" valueReference="559" description="gait reference knee_flexion_rad: cosine coefficient a_16 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0002612398086858342"/>
    </ScalarVariable>
    <!-- index 561 -->
    <ScalarVariable name="gait.series.knee_flexion.b[16]" valueReference="560" description="gait reference knee_flexion_rad: sine coefficient b_16 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0006335501104502741"/>
    </ScalarVariable>
    <!-- index 562 -->
    <ScalarVariable name="gait.series.knee_flexion.a[17]" valueReference="561" description="gait reference knee_flexion_rad: cosine coefficient a_17 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0001050848353823633"/>
    </ScalarVariable>
    <!-- index 563 -->
    <ScalarVariable name="gait.series.knee_flexion.b[17]" valueReference="562" description="gait reference knee_flexion_rad: sine coefficient b_17 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0005226629461009008"/>
    </ScalarVariable>
    <!-- index 564 -->
    <ScalarVariable name="gait.series.knee_flexion.a[18]" valueReference="563" description="gait reference knee_flexion_rad: cosine coefficient a_18 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.4527823278385933e-5"/>
    </ScalarVariable>
    <!-- index 565 -->
    <ScalarVariable name="gait.series.knee_flexion.b[18]" valueReference="564" description="gait reference knee_flexion_rad: sine coefficient b_18 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0004177207155936366"/>
    </ScalarVariable>
    <!-- index 566 -->
    <ScalarVariable name="gait.series.knee_flexion.a[19]" valueReference="565" description="gait reference knee_flexion_rad: cosine coefficient a_19 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-4.028413634317337e-5"/>
    </ScalarVariable>
    <!-- index 567 -->
    <ScalarVariable name="gait.series.knee_flexion.b[19]" valueReference="566" description="gait reference knee_flexion_rad: sine coefficient b_19 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00031052773244358604"/>
    </ScalarVariable>
    <!-- index 568 -->
    <ScalarVariable name="gait.series.knee_flexion.a[20]" valueReference="567" description="gait reference knee_flexion_rad: cosine coefficient a_20 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-7.343661784131989e-5"/>
    </ScalarVariable>
    <!-- index 569 -->
    <ScalarVariable name="gait.series.knee_flexion.b[20]" valueReference="568" description="gait reference knee_flexion_rad: sine coefficient b_20 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00022513409724077066"/>
    </ScalarVariable>
    <!-- index 570 -->
    <ScalarVariable name="gait.series.knee_flexion.a[21]" valueReference="569" description="gait reference knee_flexion_rad: cosine coefficient a_21 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-8.185695214084782e-5"/>
    </ScalarVariable>
    <!-- index 571 -->
    <ScalarVariable name="gait.series.knee_flexion.b[21]" valueReference="570" description="gait reference knee_flexion_rad: sine coefficient b_21 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00016489473528121705"/>
    </ScalarVariable>
    <!-- index 572 -->
    <ScalarVariable name="gait.series.knee_flexion.a[22]" valueReference="571" description="gait reference knee_flexion_rad: cosine coefficient a_22 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-8.803405946302858e-5"/>
    </ScalarVariable>
    <!-- index 573 -->
    <ScalarVariable name="gait.series.knee_flexion.b[22]" valueReference="572" description="gait reference knee_flexion_rad: sine coefficient b_22 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00010960856821122904"/>
    </ScalarVariable>
    <!-- index 574 -->
    <ScalarVariable name="gait.series.knee_flexion.a[23]" valueReference="573" description="gait reference knee_flexion_rad: cosine coefficient a_23 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-8.133633880627033e-5"/>
    </ScalarVariable>
    <!-- index 575 -->
    <ScalarVariable name="gait.series.knee_flexion.b[23]" valueReference="574" description="gait reference knee_flexion_rad: sine coefficient b_23 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="8.047925960507615e-5"/>
    </ScalarVariable>
    <!-- index 576 -->
    <ScalarVariable name="gait.series.knee_flexion.a[24]" valueReference="575" description="gait reference knee_flexion_rad: cosine coefficient a_24 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-7.106981265918041e-5"/>
    </ScalarVariable>
    <!-- index 577 -->
    <ScalarVariable name="gait.series.knee_flexion.b[24]" valueReference="576" description="gait reference knee_flexion_rad: sine coefficient b_24 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="4.984791543712779e-5"/>
    </ScalarVariable>
    <!-- index 578 -->
    <ScalarVariable name="gait.series.left_hip_flexion.a0" valueReference="577" description="gait reference left_hip_flexion_rad: mean a0 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.056026639785344855"/>
    </ScalarVariable>
    <!-- index 579 -->
    <ScalarVariable name="gait.series.left_hip_flexion.a[1]" valueReference="578" description="gait reference left_hip_flexion_rad: cosine coefficient a_1 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.25936898958126203"/>
    </ScalarVariable>
    <!-- index 580 -->
    <ScalarVariable name="gait.series.left_hip_flexion.b[1]" valueReference="579" description="gait reference left_hip_flexion_rad: sine coefficient b_1 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.05934826988162473"/>
    </ScalarVariable>
    <!-- index 581 -->
    <ScalarVariable name="gait.series.left_hip_flexion.a[2]" valueReference="580" description="gait reference left_hip_flexion_rad: cosine coefficient a_2 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.026979495405554582"/>
    </ScalarVariable>
    <!-- index 582 -->
    <ScalarVariable name="gait.series.left_hip_flexion.b[2]" valueReference="581" description="gait reference left_hip_flexion_rad: sine coefficient b_2 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.05389243005568253"/>
    </ScalarVariable>
    <!-- index 583 -->
    <ScalarVariable name="gait.series.left_hip_flexion.a[3]" valueReference="582" description="gait reference left_hip_flexion_rad: cosine coefficient a_3 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.011381647775598391"/>
    </ScalarVariable>
    <!-- index 584 -->
    <ScalarVariable name="gait.series.left_hip_flexion.b[3]" valueReference="583" description="gait reference left_hip_flexion_rad: sine coefficient b_3 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.026383322647539585"/>
    </ScalarVariable>
    <!-- index 585 -->
    <ScalarVariable name="gait.series.left_hip_flexion.a[4]" valueReference="584" description="gait reference left_hip_flexion_rad: cosine coefficient a_4 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.002373574955289471"/>
    </ScalarVariable>
    <!-- index 586 -->
    <ScalarVariable name="gait.series.left_hip_flexion.b[4]" valueReference="585" description="gait reference left_hip_flexion_rad: sine coefficient b_4 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0032156588985784323"/>
    </ScalarVariable>
    <!-- index 587 -->
    <ScalarVariable name="gait.series.left_hip_flexion.a[5]" valueReference="586" description="gait reference left_hip_flexion_rad: cosine coefficient a_5 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.006637290552111268"/>
    </ScalarVariable>
    <!-- index 588 -->
    <ScalarVariable name="gait.series.left_hip_flexion.b[5]" valueReference="587" description="gait reference left_hip_flexion_rad: sine coefficient b_5 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.00023465124116405653"/>
    </ScalarVariable>
    <!-- index 589 -->
    <ScalarVariable name="gait.series.left_hip_flexion.a[6]" valueReference="588" description="gait reference left_hip_flexion_rad: cosine coefficient a_6 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0006742633552851438"/>
    </ScalarVariable>
    <!-- index 590 -->
    <ScalarVariable name="gait.series.left_hip_flexion.b[6]" valueReference="589" description="gait reference left_hip_flexion_rad: sine coefficient b_6 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0019910869382881416"/>
    </ScalarVariable>
    <!-- index 591 -->
    <ScalarVariable name="gait.series.left_hip_flexion.a[7]" valueReference="590" description="gait reference left_hip_flexion_rad: cosine coefficient a_7 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.000734181413531016"/>
    </ScalarVariable>
    <!-- index 592 -->
    <ScalarVariable name="gait.series.left_hip_flexion.b[7]" valueReference="591" description="gait reference left_hip_flexion_rad: sine coefficient b_7 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0022473476948961044"/>
    </ScalarVariable>
    <!-- index 593 -->
    <ScalarVariable name="gait.series.left_hip_flexion.a[8]" valueReference="592" description="gait reference left_hip_flexion_rad: cosine coefficient a_8 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-6.844485509345116e-5"/>
    </ScalarVariable>
    <!-- index 594 -->
    <ScalarVariable name="gait.series.left_hip_flexion.b[8]" valueReference="593" description="gait reference left_hip_flexion_rad: sine coefficient b_8 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0012457239596856177"/>
    </ScalarVariable>
    <!-- index 595 -->
    <ScalarVariable name="gait.series.left_hip_flexion.a[9]" valueReference="594" description="gait reference left_hip_flexion_rad: cosine coefficient a_9 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0015714334176300145"/>
    </ScalarVariable>
    <!-- index 596 -->
    <ScalarVariable name="gait.series.left_hip_flexion.b[9]" valueReference="595" description="gait reference left_hip_flexion_rad: sine coefficient b_9 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0010377839034462362"/>
    </ScalarVariable>
    <!-- index 597 -->
    <ScalarVariable name="gait.series.left_hip_flexion.a[10]" valueReference="596" description="gait reference left_hip_flexion_rad: cosine coefficient a_10 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0012914524915978122"/>
    </ScalarVariable>
    <!-- index 598 -->
    <ScalarVariable name="gait.series.left_hip_flexion.b[10]" valueReference="597" description="gait reference left_hip_flexion_rad: sine coefficient b_10 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0003451236404534814"/>
    </ScalarVariable>
    <!-- index 599 -->
    <ScalarVariable name="gait.series.left_hip_flexion.a[11]" valueReference="598" description="gait reference left_hip_flexion_rad: cosine coefficient a_11 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0009618306355485397"/>
    </ScalarVariable>
    <!-- index 600 -->
    <ScalarVariable name="gait.series.left_hip_flexion.b[11]" valueReference="599" description="gait reference left_hip_flexion_rad: sine coefficient b_11 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.00021312299025404182"/>
    </ScalarVariable>
    <!-- index 601 -->
    <ScalarVariable name="gait.series.left_hip_flexion.a[12]" valueReference="600" description="gait reference left_hip_flexion_rad: cosine coefficient a_12 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0005690069429590711"/>
    </ScalarVariable>
    <!-- index 602 -->
    <ScalarVariable name="gait.series.left_hip_flexion.b[12]" valueReference="601" description="gait reference left_hip_flexion_rad: sine coefficient b_12 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00034300801083001766"/>
    </ScalarVariable>
    <!-- index 603 -->
    <ScalarVariable name="gait.series.left_hip_flexion.a[13]" valueReference="602" description="gait reference left_hip_flexion_rad: cosine coefficient a_13 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.00026536135792049504"/>
    </ScalarVariable>
    <!-- index 604 -->
    <ScalarVariable name="gait.series.left_hip_flexion.b[13]" valueReference="603" description="gait reference left_hip_flexion_rad: sine coefficient b_13 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0003070817048371533"/>
    </ScalarVariable>
    <!-- index 605 -->
    <ScalarVariable name="gait.series.left_hip_flexion.a[14]" valueReference="604" description="gait reference left_hip_flexion_rad: cosine coefficient a_14 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00016475771977234684"/>
    </ScalarVariable>
    <!-- index 606 -->
    <ScalarVariable name="gait.series.left_hip_flexion.b[14]" valueReference="605" description="gait reference left_hip_flexion_rad: sine coefficient b_14 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00023021562154632594"/>
    </ScalarVariable>
    <!-- index 607 -->
    <ScalarVariable name="gait.series.left_hip_flexion.a[15]" valueReference="606" description="gait reference left_hip_flexion_rad: cosine coefficient a_15 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.00013043391192735167"/>
    </ScalarVariable>
    <!-- index 608 -->
    <ScalarVariable name="gait.series.left_hip_flexion.b[15]" valueReference="607" description="gait reference left_hip_flexion_rad: sine coefficient b_15 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.000203904422473803"/>
    </ScalarVariable>
    <!-- index 609 -->
    <ScalarVariable name="gait.series.left_hip_flexion.a[16]" valueReference="608" description="gait reference left_hip_flexion_rad: cosine coefficient a_16 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="5.484091680740611e-5"/>
    </ScalarVariable>
    <!-- index 610 -->
    <ScalarVariable name="gait.series.left_hip_flexion.b[16]" valueReference="609" description="gait reference left_hip_flexion_rad: sine coefficient b_16 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0001787874041675292"/>
    </ScalarVariable>
    <!-- index 611 -->
    <ScalarVariable name="gait.series.left_hip_flexion.a[17]" valueReference="610" description="gait reference left_hip_flexion_rad: cosine coefficient a_17 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="5.609318770622477e-6"/>
    </ScalarVariable>
    <!-- index 612 -->
    <ScalarVariable name="gait.series.left_hip_flexion.b[17]" valueReference="611" description="gait reference left_hip_flexion_rad: sine coefficient b_17 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.00015446332614800007"/>
    </ScalarVariable>
    <!-- index 613 -->
    <ScalarVariable name="gait.series.left_hip_flexion.a[18]" valueReference="612" description="gait reference left_hip_flexion_rad: cosine coefficient a_18 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-3.939741825169573e-5"/>
    </ScalarVariable>
    <!-- index 614 -->
    <ScalarVariable name="gait.series.left_hip_flexion.b[18]" valueReference="613" description="gait reference left_hip_flexion_rad: sine coefficient b_18 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00011475780555324688"/>
    </ScalarVariable>
    <!-- index 615 -->
    <ScalarVariable name="gait.series.left_hip_flexion.a[19]" valueReference="614" description="gait reference left_hip_flexion_rad: cosine coefficient a_19 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="3.712199134317295e-5"/>
    </ScalarVariable>
    <!-- index 616 -->
    <ScalarVariable name="gait.series.left_hip_flexion.b[19]" valueReference="615" description="gait reference left_hip_flexion_rad: sine coefficient b_19 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-6.527517325578816e-5"/>
    </ScalarVariable>
    <!-- index 617 -->
    <ScalarVariable name="gait.series.left_hip_flexion.a[20]" valueReference="616" description="gait reference left_hip_flexion_rad: cosine coefficient a_20 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-3.935548455531718e-5"/>
    </ScalarVariable>
    <!-- index 618 -->
    <ScalarVariable name="gait.series.left_hip_flexion.b[20]" valueReference="617" description="gait reference left_hip_flexion_rad: sine coefficient b_20 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="3.72760830225391e-5"/>
    </ScalarVariable>
    <!-- index 619 -->
    <ScalarVariable name="gait.series.left_hip_flexion.a[21]" valueReference="618" description="gait reference left_hip_flexion_rad: cosine coefficient a_21 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="2.6471621063943933e-5"/>
    </ScalarVariable>
    <!-- index 620 -->
    <ScalarVariable name="gait.series.left_hip_flexion.b[21]" valueReference="619" description="gait reference left_hip_flexion_rad: sine coefficient b_21 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-2.3524695561813096e-5"/>
    </ScalarVariable>
    <!-- index 621 -->
    <ScalarVariable name="gait.series.left_hip_flexion.a[22]" valueReference="620" description="gait reference left_hip_flexion_rad: cosine coefficient a_22 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-2.16245683810746e-5"/>
    </ScalarVariable>
    <!-- index 622 -->
    <ScalarVariable name="gait.series.left_hip_flexion.b[22]" valueReference="621" description="gait reference left_hip_flexion_rad: sine coefficient b_22 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.4198580529019525e-5"/>
    </ScalarVariable>
    <!-- index 623 -->
    <ScalarVariable name="gait.series.left_hip_flexion.a[23]" valueReference="622" description="gait reference left_hip_flexion_rad: cosine coefficient a_23 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.966106291486623e-5"/>
    </ScalarVariable>
    <!-- index 624 -->
    <ScalarVariable name="gait.series.left_hip_flexion.b[23]" valueReference="623" description="gait reference left_hip_flexion_rad: sine coefficient b_23 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-9.016218144148109e-6"/>
    </ScalarVariable>
    <!-- index 625 -->
    <ScalarVariable name="gait.series.left_hip_flexion.a[24]" valueReference="624" description="gait reference left_hip_flexion_rad: cosine coefficient a_24 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-8.430547739130698e-6"/>
    </ScalarVariable>
    <!-- index 626 -->
    <ScalarVariable name="gait.series.left_hip_flexion.b[24]" valueReference="625" description="gait reference left_hip_flexion_rad: sine coefficient b_24 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="2.4356420499997483e-6"/>
    </ScalarVariable>
    <!-- index 627 -->
    <ScalarVariable name="gait.series.left_hip_adduction.a0" valueReference="626" description="gait reference left_hip_adduction_rad: mean a0 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="-0.016619897802116014"/>
    </ScalarVariable>
    <!-- index 628 -->
    <ScalarVariable name="gait.series.left_hip_adduction.a[1]" valueReference="627" description="gait reference left_hip_adduction_rad: cosine coefficient a_1 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.009692634150171929"/>
    </ScalarVariable>
    <!-- index 629 -->
    <ScalarVariable name="gait.series.left_hip_adduction.b[1]" valueReference="628" description="gait reference left_hip_adduction_rad: sine coefficient b_1 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.07617198142230806"/>
    </ScalarVariable>
    <!-- index 630 -->
    <ScalarVariable name="gait.series.left_hip_adduction.a[2]" valueReference="629" description="gait reference left_hip_adduction_rad: cosine coefficient a_2 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.007386893494557853"/>
    </ScalarVariable>
    <!-- index 631 -->
    <ScalarVariable name="gait.series.left_hip_adduction.b[2]" valueReference="630" description="gait reference left_hip_adduction_rad: sine coefficient b_2 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.00769729659422539"/>
    </ScalarVariable>
    <!-- index 632 -->
    <ScalarVariable name="gait.series.left_hip_adduction.a[3]" valueReference="631" description="gait reference left_hip_adduction_rad: cosine coefficient a_3 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.02126393306796015"/>
    </ScalarVariable>
    <!-- index 633 -->
    <ScalarVariable name="gait.series.left_hip_adduction.b[3]" valueReference="632" description="gait reference left_hip_adduction_rad: sine coefficient b_3 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.004845899685266775"/>
    </ScalarVariable>
    <!-- index 634 -->
    <ScalarVariable name="gait.series.left_hip_adduction.a[4]" valueReference="633" description="gait reference left_hip_adduction_rad: cosine coefficient a_4 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.00275113956427127"/>
    </ScalarVariable>
    <!-- index 635 -->
    <ScalarVariable name="gait.series.left_hip_adduction.b[4]" valueReference="634" description="gait reference left_hip_adduction_rad: sine coefficient b_4 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.004197380307827842"/>
    </ScalarVariable>
    <!-- index 636 -->
    <ScalarVariable name="gait.series.left_hip_adduction.a[5]" valueReference="635" description="gait reference left_hip_adduction_rad: cosine coefficient a_5 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0007576136166394583"/>
    </ScalarVariable>
    <!-- index 637 -->
    <ScalarVariable name="gait.series.left_hip_adduction.b[5]" valueReference="636" description="gait reference left_hip_adduction_rad: sine coefficient b_5 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.00029100955511524214"/>
    </ScalarVariable>
    <!-- index 638 -->
    <ScalarVariable name="gait.series.left_hip_adduction.a[6]" valueReference="637" description="gait reference left_hip_adduction_rad: cosine coefficient a_6 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0013737316248797833"/>
    </ScalarVariable>
    <!-- index 639 -->
    <ScalarVariable name="gait.series.left_hip_adduction.b[6]" valueReference="638" description="gait reference left_hip_adduction_rad: sine coefficient b_6 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0013510110774548813"/>
    </ScalarVariable>
    <!-- index 640 -->
    <ScalarVariable name="gait.series.left_hip_adduction.a[7]" valueReference="639" description="gait reference left_hip_adduction_rad: cosine coefficient a_7 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.002070190379274634"/>
    </ScalarVariable>
    <!-- index 641 -->
    <ScalarVariable name="gait.series.left_hip_adduction.b[7]" valueReference="640" description="gait reference left_hip_adduction_rad: sine coefficient b_7 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0018141469247953028"/>
    </ScalarVariable>
    <!-- index 642 -->
    <ScalarVariable name="gait.series.left_hip_adduction.a[8]" valueReference="641" description="gait reference left_hip_adduction_rad: cosine coefficient a_8 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00020368680908668915"/>
    </ScalarVariable>
    <!-- index 643 -->
    <ScalarVariable name="gait.series.left_hip_adduction.b[8]" valueReference="642" description="gait reference left_hip_adduction_rad: sine coefficient b_8 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0006322236570411624"/>
    </ScalarVariable>
    <!-- index 644 -->
    <ScalarVariable name="gait.series.left_hip_adduction.a[9]" valueReference="643" description="gait reference left_hip_adduction_rad: cosine coefficient a_9 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0010268318708644248"/>
    </ScalarVariable>
    <!-- index 645 -->
    <ScalarVariable name="gait.series.left_hip_adduction.b[9]" valueReference="644" description="gait reference left_hip_adduction_rad: sine coefficient b_9 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0005936513067592421"/>
    </ScalarVariable>
    <!-- index 646 -->
    <ScalarVariable name="gait.series.left_hip_adduction.a[10]" valueReference="645" description="gait reference left_hip_adduction_rad: cosine coefficient a_10 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00041206330795547503"/>
    </ScalarVariable>
    <!-- index 647 -->
    <ScalarVariable name="gait.series.left_hip_adduction.b[10]" valueReference="646" description="gait reference left_hip_adduction_rad: sine coefficient b_10 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00021124201511225554"/>
    </ScalarVariable>
    <!-- index 648 -->
    <ScalarVariable name="gait.series.left_hip_adduction.a[11]" valueReference="647" description="gait reference left_hip_adduction_rad: cosine coefficient a_11 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.00022258498633569127"/>
    </ScalarVariable>
    <!-- index 649 -->
    <ScalarVariable name="gait.series.left_hip_adduction.b[11]" valueReference="648" description="gait reference left_hip_adduction_rad: sine coefficient b_11 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0003716144582394269"/>
    </ScalarVariable>
    <!-- index 650 -->
    <ScalarVariable name="gait.series.left_hip_adduction.a[12]" valueReference="649" description="gait reference left_hip_adduction_rad: cosine coefficient a_12 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-4.8756617673260675e-5"/>
    </ScalarVariable>
    <!-- index 651 -->
    <ScalarVariable name="gait.series.left_hip_adduction.b[12]" valueReference="650" description="gait reference left_hip_adduction_rad: sine coefficient b_12 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00026693390198829575"/>
    </ScalarVariable>
    <!-- index 652 -->
    <ScalarVariable name="gait.series.left_hip_adduction.a[13]" valueReference="651" description="gait reference left_hip_adduction_rad: cosine coefficient a_13 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-6.63679768211085e-6"/>
    </ScalarVariable>
    <!-- index 653 -->
    <ScalarVariable name="gait.series.left_hip_adduction.b[13]" valueReference="652" description="gait reference left_hip_adduction_rad: sine coefficient b_13 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-7.854844509230442e-5"/>
    </ScalarVariable>
    <!-- index 654 -->
    <ScalarVariable name="gait.series.left_hip_adduction.a[14]" valueReference="653" description="gait reference left_hip_adduction_rad: cosine coefficient a_14 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-5.582612957391179e-5"/>
    </ScalarVariable>
    <!-- index 655 -->
    <ScalarVariable name="gait.series.left_hip_adduction.b[14]" valueReference="654" description="gait reference left_hip_adduction_rad: sine coefficient b_14 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="5.191430039098796e-5"/>
    </ScalarVariable>
    <!-- index 656 -->
    <ScalarVariable name="gait.series.left_hip_adduction.a[15]" valueReference="655" description="gait reference left_hip_adduction_rad: cosine coefficient a_15 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="3.8792672942375025e-5"/>
    </ScalarVariable>
    <!-- index 657 -->
    <ScalarVariable name="gait.series.left_hip_adduction.b[15]" valueReference="656" description="gait reference left_hip_adduction_rad: sine coefficient b_15 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.5019382510604262e-5"/>
    </ScalarVariable>
    <!-- index 658 -->
    <ScalarVariable name="gait.series.left_hip_adduction.a[16]" valueReference="657" description="gait reference left_hip_adduction_rad: cosine coefficient a_16 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-5.576440875623941e-5"/>
    </ScalarVariable>
    <!-- index 659 -->
    <ScalarVariable name="gait.series.left_hip_adduction.b[16]" valueReference="658" description="gait reference left_hip_adduction_rad: sine coefficient b_16 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-5.990313628864691e-6"/>
    </ScalarVariable>
    <!-- index 660 -->
    <ScalarVariable name="gait.series.left_hip_adduction.a[17]" valueReference="659" description="gait reference left_hip_adduction_rad: cosine coefficient a_17 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="3.817414077944642e-5"/>
    </ScalarVariable>
    <!-- index 661 -->
    <ScalarVariable name="gait.series.left_hip_adduction.b[17]" valueReference="660" description="gait reference left_hip_adduction_rad: sine coefficient b_17 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="7.028797460630244e-6"/>
    </ScalarVariable>
    <!-- index 662 -->
    <ScalarVariable name="gait.series.left_hip_adduction.a[18]" valueReference="661" description="gait reference left_hip_adduction_rad: cosine coefficient a_18 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-3.833438854335148e-5"/>
    </ScalarVariable>
    <!-- index 663 -->
    <ScalarVariable name="gait.series.left_hip_adduction.b[18]" valueReference="662" description="gait reference left_hip_adduction_rad: sine coefficient b_18 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.5594889791490112e-5"/>
    </ScalarVariable>
    <!-- index 664 -->
    <ScalarVariable name="gait.series.left_hip_adduction.a[19]" valueReference="663" description="gait reference left_hip_adduction_rad: cosine coefficient a_19 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.7699869605610473e-5"/>
    </ScalarVariable>
    <!-- index 665 -->
    <ScalarVariable name="gait.series.left_hip_adduction.b[19]" valueReference="664" description="gait reference left_hip_adduction_rad: sine coefficient b_19 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.927749193744214e-5"/>
    </ScalarVariable>
    <!-- index 666 -->
    <ScalarVariable name="gait.series.left_hip_adduction.a[20]" valueReference="665" description="gait reference left_hip_adduction_rad: cosine coefficient a_20 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-2.1377716232056864e-5"/>
    </ScalarVariable>
    <!-- index 667 -->
    <ScalarVariable name="gait.series.left_hip_adduction.b[20]" valueReference="666" description="gait reference left_hip_adduction_rad: sine coefficient b_20 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-2.5790607941383384e-5"/>
    </ScalarVariable>
    <!-- index 668 -->
    <ScalarVariable name="gait.series.left_hip_adduction.a[21]" valueReference="667" description="gait reference left_hip_adduction_rad: cosine coefficient a_21 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.0832060503652363e-5"/>
    </ScalarVariable>
    <!-- index 669 -->
    <ScalarVariable name="gait.series.left_hip_adduction.b[21]" valueReference="668" description="gait reference left_hip_adduction_rad: sine coefficient b_21 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="2.6781142122139493e-5"/>
    </ScalarVariable>
    <!-- index 670 -->
    <ScalarVariable name="gait.series.left_hip_adduction.a[22]" valueReference="669" description="gait reference left_hip_adduction_rad: cosine coefficient a_22 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.3373315774677073e-5"/>
    </ScalarVariable>
    <!-- index 671 -->
    <ScalarVariable name="gait.series.left_hip_adduction.b[22]" valueReference="670" description="gait reference left_hip_adduction_rad: sine coefficient b_22 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.5420805567806358e-5"/>
    </ScalarVariable>
    <!-- index 672 -->
    <ScalarVariable name="gait.series.left_hip_adduction.a[23]" valueReference="671" description="gait reference left_hip_adduction_rad: cosine coefficient a_23 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="7.3770125394728465e-6"/>
    </ScalarVariable>
    <!-- index 673 -->
    <ScalarVariable name="gait.series.left_hip_adduction.b[23]" valueReference="672" description="gait reference left_hip_adduction_rad: sine coefficient b_23 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.6340370220098115e-5"/>
    </ScalarVariable>
    <!-- index 674 -->
    <ScalarVariable name="gait.series.left_hip_adduction.a[24]" valueReference="673" description="gait reference left_hip_adduction_rad: cosine coefficient a_24 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.390924942616233e-5"/>
    </ScalarVariable>
    <!-- index 675 -->
    <ScalarVariable name="gait.series.left_hip_adduction.b[24]" valueReference="674" description="gait reference left_hip_adduction_rad: sine coefficient b_24 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.2280933164186347e-5"/>
    </ScalarVariable>
    <!-- index 676 -->
    <ScalarVariable name="gait.series.left_knee_flexion.a0" valueReference="675" description="gait reference left_knee_flexion_rad: mean a0 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.273594148351202"/>
    </ScalarVariable>
    <!-- index 677 -->
    <ScalarVariable name="gait.series.left_knee_flexion.a[1]" valueReference="676" description="gait reference left_knee_flexion_rad: cosine coefficient a_1 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.018952036036742725"/>
    </ScalarVariable>
    <!-- index 678 -->
    <ScalarVariable name="gait.series.left_knee_flexion.b[1]" valueReference="677" description="gait reference left_knee_flexion_rad: sine coefficient b_1 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.36825036355093865"/>
    </ScalarVariable>
    <!-- index 679 -->
    <ScalarVariable name="gait.series.left_knee_flexion.a[2]" valueReference="678" description="gait reference left_knee_flexion_rad: cosine coefficient a_2 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.2390554172706286"/>
    </ScalarVariable>
    <!-- index 680 -->
    <ScalarVariable name="gait.series.left_knee_flexion.b[2]" valueReference="679" description="gait reference left_knee_flexion_rad: sine coefficient b_2 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.012527105632548259"/>
    </ScalarVariable>
    <!-- index 681 -->
    <ScalarVariable name="gait.series.left_knee_flexion.a[3]" valueReference="680" description="gait reference left_knee_flexion_rad: cosine coefficient a_3 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.01601351554990729"/>
    </ScalarVariable>
    <!-- index 682 -->
    <ScalarVariable name="gait.series.left_knee_flexion.b[3]" valueReference="681" description="gait reference left_knee_flexion_rad: sine coefficient b_3 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.09951618951684323"/>
    </ScalarVariable>
    <!-- index 683 -->
    <ScalarVariable name="gait.series.left_knee_flexion.a[4]" valueReference="682" description="gait reference left_knee_flexion_rad: cosine coefficient a_4 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.008584084794234618"/>
    </ScalarVariable>
    <!-- index 684 -->
    <ScalarVariable name="gait.series.left_knee_flexion.b[4]" valueReference="683" description="gait reference left_knee_flexion_rad: sine coefficient b_4 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.003342211842500755"/>
    </ScalarVariable>
    <!-- index 685 -->
    <ScalarVariable name="gait.series.left_knee_flexion.a[5]" valueReference="684" description="gait reference left_knee_flexion_rad: cosine coefficient a_5 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.013710433771379255"/>
    </ScalarVariable>
    <!-- index 686 -->
    <ScalarVariable name="gait.series.left_knee_flexion.b[5]" valueReference="685" description="gait reference left_knee_flexion_rad: sine coefficient b_5 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.005808021753451393"/>
    </ScalarVariable>
    <!-- index 687 -->
    <ScalarVariable name="gait.series.left_knee_flexion.a[6]" valueReference="686" description="gait reference left_knee_flexion_rad: cosine coefficient a_6 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.001808936064987109"/>
    </ScalarVariable>
    <!-- index 688 -->
    <ScalarVariable name="gait.series.left_knee_flexion.b[6]" valueReference="687" description="gait reference left_knee_flexion_rad: sine coefficient b_6 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.008306717897768257"/>
    </ScalarVariable>
    <!-- index 689 -->
    <ScalarVariable name="gait.series.left_knee_flexion.a[7]" valueReference="688" description="gait reference left_knee_flexion_rad: cosine coefficient a_7 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0016020101937375463"/>
    </ScalarVariable>
    <!-- index 690 -->
    <ScalarVariable name="gait.series.left_knee_flexion.b[7]" valueReference="689" description="gait reference left_knee_flexion_rad: sine coefficient b_7 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0005882491775655479"/>
    </ScalarVariable>
    <!-- index 691 -->
    <ScalarVariable name="gait.series.left_knee_flexion.a[8]" valueReference="690" description="gait reference left_knee_flexion_rad: cosine coefficient a_8 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.002630699646615128"/>
    </ScalarVariable>
    <!-- index 692 -->
    <ScalarVariable name="gait.series.left_knee_flexion.b[8]" valueReference="691" description="gait reference left_knee_flexion_rad: sine coefficient b_8 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.00011882818711399178"/>
    </ScalarVariable>
    <!-- index 693 -->
    <ScalarVariable name="gait.series.left_knee_flexion.a[9]" valueReference="692" description="gait reference left_knee_flexion_rad: cosine coefficient a_9 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0034050406518115277"/>
    </ScalarVariable>
    <!-- index 694 -->
    <ScalarVariable name="gait.series.left_knee_flexion.b[9]" valueReference="693" description="gait reference left_knee_flexion_rad: sine coefficient b_9 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0002655353753462528"/>
    </ScalarVariable>
    <!-- index 695 -->
    <ScalarVariable name="gait.series.left_knee_flexion.a[10]" valueReference="694" description="gait reference left_knee_flexion_rad: cosine coefficient a_10 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0030596342229765737"/>
    </ScalarVariable>
    <!-- index 696 -->
    <ScalarVariable name="gait.series.left_knee_flexion.b[10]" valueReference="695" description="gait reference left_knee_flexion_rad: sine coefficient b_10 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0005494539166609508"/>
    </ScalarVariable>
    <!-- index 697 -->
    <ScalarVariable name="gait.series.left_knee_flexion.a[11]" valueReference="696" description="gait reference left_knee_flexion_rad: cosine coefficient a_11 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0022872987495453"/>
    </ScalarVariable>
    <!-- index 698 -->
    <ScalarVariable name="gait.series.left_knee_flexion.b[11]" valueReference="697" description="gait reference left_knee_flexion_rad: sine coefficient b_11 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0008737029546574329"/>
    </ScalarVariable>
    <!-- index 699 -->
    <ScalarVariable name="gait.series.left_knee_flexion.a[12]" valueReference="698" description="gait reference left_knee_flexion_rad: cosine coefficient a_12 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0013688606656408631"/>
    </ScalarVariable>
    <!-- index 700 -->
    <ScalarVariable name="gait.series.left_knee_flexion.b[12]" valueReference="699" description="gait reference left_knee_flexion_rad: sine coefficient b_12 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0011708027940443868"/>
    </ScalarVariable>
    <!-- index 701 -->
    <ScalarVariable name="gait.series.left_knee_flexion.a[13]" valueReference="700" description="gait reference left_knee_flexion_rad: cosine coefficient a_13 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0009423732464398131"/>
    </ScalarVariable>
    <!-- index 702 -->
    <ScalarVariable name="gait.series.left_knee_flexion.b[13]" valueReference="701" description="gait reference left_knee_flexion_rad: sine coefficient b_13 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0010011915873353685"/>
    </ScalarVariable>
    <!-- index 703 -->
    <ScalarVariable name="gait.series.left_knee_flexion.a[14]" valueReference="702" description="gait reference left_knee_flexion_rad: cosine coefficient a_14 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0006390679154395633"/>
    </ScalarVariable>
    <!-- index 704 -->
    <ScalarVariable name="gait.series.left_knee_flexion.b[14]" valueReference="703" description="gait reference left_knee_flexion_rad: sine coefficient b_14 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0007650019417031282"/>
    </ScalarVariable>
    <!-- index 705 -->
    <ScalarVariable name="gait.series.left_knee_flexion.a[15]" valueReference="704" description="gait reference left_knee_flexion_rad: cosine coefficient a_15 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.00046248805659432834"/>
    </ScalarVariable>
    <!-- index 706 -->
    <ScalarVariable name="gait.series.left_knee_flexion.b[15]" valueReference="705" description="gait reference left_knee_flexion_rad: sine coefficient b_15 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0007149067685368382"/>
    </ScalarVariable>
    <!-- index 707 -->
    <ScalarVariable name="gait.series.left_knee_flexion.a[16]" valueReference="706" description="gait reference left_knee_flexion_rad: cosine coefficient a_16 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0002612398086858342"/>
    </ScalarVariable>
    <!-- index 708 -->
    <ScalarVariable name="gait.series.left_knee_flexion.b[16]" valueReference="707" description="gait reference left_knee_flexion_rad: sine coefficient b_16 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0006335501104502741"/>
    </ScalarVariable>
    <!-- index 709 -->
    <ScalarVariable name="gait.series.left_knee_flexion.a[17]" valueReference="708" description="gait reference left_knee_flexion_rad: cosine coefficient a_17 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0001050848353823633"/>
    </ScalarVariable>
    <!-- index 710 -->
    <ScalarVariable name="gait.series.left_knee_flexion.b[17]" valueReference="709" description="gait reference left_knee_flexion_rad: sine coefficient b_17 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.0005226629461009008"/>
    </ScalarVariable>
    <!-- index 711 -->
    <ScalarVariable name="gait.series.left_knee_flexion.a[18]" valueReference="710" description="gait reference left_knee_flexion_rad: cosine coefficient a_18 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.4527823278385933e-5"/>
    </ScalarVariable>
    <!-- index 712 -->
    <ScalarVariable name="gait.series.left_knee_flexion.b[18]" valueReference="711" description="gait reference left_knee_flexion_rad: sine coefficient b_18 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0004177207155936366"/>
    </ScalarVariable>
    <!-- index 713 -->
    <ScalarVariable name="gait.series.left_knee_flexion.a[19]" valueReference="712" description="gait reference left_knee_flexion_rad: cosine coefficient a_19 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="4.028413634317337e-5"/>
    </ScalarVariable>
    <!-- index 714 -->
    <ScalarVariable name="gait.series.left_knee_flexion.b[19]" valueReference="713" description="gait reference left_knee_flexion_rad: sine coefficient b_19 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.00031052773244358604"/>
    </ScalarVariable>
    <!-- index 715 -->
    <ScalarVariable name="gait.series.left_knee_flexion.a[20]" valueReference="714" description="gait reference left_knee_flexion_rad: cosine coefficient a_20 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-7.343661784131989e-5"/>
    </ScalarVariable>
    <!-- index 716 -->
    <ScalarVariable name="gait.series.left_knee_flexion.b[20]" valueReference="715" description="gait reference left_knee_flexion_rad: sine coefficient b_20 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00022513409724077066"/>
    </ScalarVariable>
    <!-- index 717 -->
    <ScalarVariable name="gait.series.left_knee_flexion.a[21]" valueReference="716" description="gait reference left_knee_flexion_rad: cosine coefficient a_21 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="8.185695214084782e-5"/>
    </ScalarVariable>
    <!-- index 718 -->
    <ScalarVariable name="gait.series.left_knee_flexion.b[21]" valueReference="717" description="gait reference left_knee_flexion_rad: sine coefficient b_21 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-0.00016489473528121705"/>
    </ScalarVariable>
    <!-- index 719 -->
    <ScalarVariable name="gait.series.left_knee_flexion.a[22]" valueReference="718" description="gait reference left_knee_flexion_rad: cosine coefficient a_22 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-8.803405946302858e-5"/>
    </ScalarVariable>
    <!-- index 720 -->
    <ScalarVariable name="gait.series.left_knee_flexion.b[22]" valueReference="719" description="gait reference left_knee_flexion_rad: sine coefficient b_22 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.00010960856821122904"/>
    </ScalarVariable>
    <!-- index 721 -->
    <ScalarVariable name="gait.series.left_knee_flexion.a[23]" valueReference="720" description="gait reference left_knee_flexion_rad: cosine coefficient a_23 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="8.133633880627033e-5"/>
    </ScalarVariable>
    <!-- index 722 -->
    <ScalarVariable name="gait.series.left_knee_flexion.b[23]" valueReference="721" description="gait reference left_knee_flexion_rad: sine coefficient b_23 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-8.047925960507615e-5"/>
    </ScalarVariable>
    <!-- index 723 -->
    <ScalarVariable name="gait.series.left_knee_flexion.a[24]" valueReference="722" description="gait reference left_knee_flexion_rad: cosine coefficient a_24 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-7.106981265918041e-5"/>
    </ScalarVariable>
    <!-- index 724 -->
    <ScalarVariable name="gait.series.left_knee_flexion.b[24]" valueReference="723" description="gait reference left_knee_flexion_rad: sine coefficient b_24 (rad) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="4.984791543712779e-5"/>
    </ScalarVariable>
    <!-- index 725 -->
    <ScalarVariable name="objective.rate" valueReference="724" description="d(objective.value)/dt: the objective&apos;s integrand Σ ((q − q_d)/d)^n (the state derivative of objective.value in Model Exchange)" causality="local" variability="continuous">
      <Real derivative="95"/>
    </ScalarVariable>
    <!-- index 726 -->
    <ScalarVariable name="event.divergence_margin_psi" valueReference="725" description="event indicator: divergence limit − |psi| (a run ends when it crosses 0)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 727 -->
    <ScalarVariable name="event.divergence_margin_theta" valueReference="726" description="event indicator: divergence limit − |theta| (a run ends when it crosses 0)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 728 -->
    <ScalarVariable name="event.divergence_margin_phi" valueReference="727" description="event indicator: divergence limit − |phi| (a run ends when it crosses 0)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 729 -->
    <ScalarVariable name="device.rod[1].length_margin" valueReference="728" description="event indicator: spring length of rod 1 − 1 mm (a run ends when it crosses 0); 1 m for a rod with neither spring nor damper" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 730 -->
    <ScalarVariable name="device.rod[2].length_margin" valueReference="729" description="event indicator: spring length of rod 2 − 1 mm (a run ends when it crosses 0); 1 m for a rod with neither spring nor damper" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 731 -->
    <ScalarVariable name="device.rod[3].length_margin" valueReference="730" description="event indicator: spring length of rod 3 − 1 mm (a run ends when it crosses 0); 1 m for a rod with neither spring nor damper" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 732 -->
    <ScalarVariable name="device.rod[4].length_margin" valueReference="731" description="event indicator: spring length of rod 4 − 1 mm (a run ends when it crosses 0); 1 m for a rod with neither spring nor damper" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 733 -->
    <ScalarVariable name="device.rod[5].length_margin" valueReference="732" description="event indicator: spring length of rod 5 − 1 mm (a run ends when it crosses 0); 1 m for a rod with neither spring nor damper" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 734 -->
    <ScalarVariable name="device.rod[6].length_margin" valueReference="733" description="event indicator: spring length of rod 6 − 1 mm (a run ends when it crosses 0); 1 m for a rod with neither spring nor damper" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies="73 74 75 76 77 78 79 80 81 82 95"/>
      <Unknown index="84" dependencies="73 74 75 76 77 78 79 80 81 82 95"/>
      <Unknown index="85" dependencies="73 74 75 76 77 78 79 80 81 82 95"/>
      <Unknown index="86" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="87" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="88" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="89" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="90" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="91" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="92" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="93" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="94" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="97" dependencies="73 77 78 79 80 81 82 95"/>
      <Unknown index="98" dependencies="74 77 78 79 80 81 82 95"/>
      <Unknown index="99" dependencies="75 77 78 79 80 81 82 95"/>
      <Unknown index="100" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="101" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="102" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="103" dependencies="73 74 75 76 77 78 79 80 81 82 95"/>
      <Unknown index="104" dependencies="73 74 75 76 77 78 79 80 81 82 95"/>
      <Unknown index="105" dependencies="73 74 75 76 77 78 79 80 81 82 95"/>
      <Unknown index="106" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="107" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="108" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="109" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="110" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="111" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="112" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="113" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="114" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="115" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="116" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="117" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="118" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="119" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="120" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="121" dependencies="73 74 75 76 77 78 79 80 81 82 95"/>
      <Unknown index="122" dependencies="73 74 75 76 77 78 79 80 81 82 95"/>
      <Unknown index="123" dependencies="73 74 75 76 77 78 79 80 81 82 95"/>
      <Unknown index="124" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="125" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="126" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="127" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="128" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="129" dependencies="77 78 79 80 81 82 95"/>
      <Unknown index="130" dependencies="77 78 79 80 81 82 95"/>
    </Outputs>
    <Derivatives>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="725"/>
    </Derivatives>
    <InitialUnknowns>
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
      <Unknown index="725"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
