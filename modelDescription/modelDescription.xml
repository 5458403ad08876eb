<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="PelvicAssist"
  guid="{721c3ffa-cc8f-8bc8-b14d-49e7bb1f8410}"
  description="Pelvis and passive pelvic assist device during treadmill walking: Newton–Euler dynamics of the pelvis (ψ, θ, φ) with six spring–mass rods and body-weight support, prescribed single-support gait (Fukuchi 2018, OpenSim gait2354), fixed-step RK4 landing on every stance switch"
  version="0.2.0"
  license="MIT"
  generationTool="pelvic-assist 0.2.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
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
    <Category name="logEvents" description="simulation events: stance switches, divergence (fmi2Discard, always reported), tunable parameter changes"/>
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
      <Real unit="N.m" nominal="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="input.hip_torque_y" valueReference="73" description="external stance-hip torque, y component (N frame), added to the patient&apos;s a·τ_d; held over each communication step" causality="input" variability="continuous">
      <Real unit="N.m" nominal="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="input.hip_torque_z" valueReference="74" description="external stance-hip torque, z component (N frame), added to the patient&apos;s a·τ_d; held over each communication step" causality="input" variability="continuous">
      <Real unit="N.m" nominal="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="input.support_force" valueReference="75" description="extra vertical (upward) support force at the pelvis COM, added to f_g; held over each communication step" causality="input" variability="continuous">
      <Real unit="N" nominal="100.0" start="0.0"/>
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
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="pelvis.theta_dot" valueReference="80" description="rate of theta" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="pelvis.phi_dot" valueReference="81" description="rate of phi" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="pelvis.psi_ddot" valueReference="82" description="acceleration of psi (forward dynamics at the current state and inputs; 0 after a divergence)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="pelvis.theta_ddot" valueReference="83" description="acceleration of theta (forward dynamics at the current state and inputs; 0 after a divergence)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="pelvis.phi_ddot" valueReference="84" description="acceleration of phi (forward dynamics at the current state and inputs; 0 after a divergence)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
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
    <ScalarVariable name="stance.knee" valueReference="123" description="stance knee flexion (full extension = 0 when the leg cannot reach)" causality="output" variability="continuous" initial="calculated">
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
    <ScalarVariable name="stance.reach_ratio" valueReference="129" description="stance hip–ankle distance / leg length (&gt; 1: the leg cannot reach, knee reported straight)" causality="output" variability="continuous" initial="calculated">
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
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies="73 74 75 76"/>
      <Unknown index="84" dependencies="73 74 75 76"/>
      <Unknown index="85" dependencies="73 74 75 76"/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies="73"/>
      <Unknown index="98" dependencies="74"/>
      <Unknown index="99" dependencies="75"/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies="73 74 75 76"/>
      <Unknown index="104" dependencies="73 74 75 76"/>
      <Unknown index="105" dependencies="73 74 75 76"/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies="73 74 75 76"/>
      <Unknown index="122" dependencies="73 74 75 76"/>
      <Unknown index="123" dependencies="73 74 75 76"/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
    </Outputs>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
