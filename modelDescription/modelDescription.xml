<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="escooter" guid="{9466020f-43f5-74ee-8fde-8179639e37f5}" description="E-scooter ride vibration (Cano-Moreno et al. 2021): 3-DOF frame+rider, front suspension, tyres with lift-off, built-in ISO 8608 road, ISO 2631-1 comfort and health evaluation" version="0.1.0" generationTool="escooter-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="2">
  <ModelExchange modelIdentifier="escooter" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="false" canSerializeFMUstate="false" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="escooter" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m/s3">
      <BaseUnit m="1" s="-3"/>
    </Unit>
    <Unit name="m2/s3">
      <BaseUnit m="2" s="-3"/>
    </Unit>
    <Unit name="m2/s4">
      <BaseUnit m="2" s="-4"/>
    </Unit>
    <Unit name="m4/s7">
      <BaseUnit m="4" s="-7"/>
    </Unit>
    <Unit name="m4/s8">
      <BaseUnit m="4" s="-8"/>
    </Unit>
    <Unit name="m/s1.75">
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
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/m">
      <BaseUnit m="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="rad/s3">
      <BaseUnit s="-3" rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Lifecycle calls: instantiation, initialisation, reset, termination"/>
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls whose values were rejected (fmi2Discard)"/>
    <Category name="logStatusError" description="Calls that failed (fmi2Error): illegal call sequences, bad arguments"/>
    <Category name="logStatusFatal" description="Internal faults (fmi2Fatal)"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="180" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="road_height" valueReference="1" description="External road elevation under the front wheel, added to the built-in road" causality="input" variability="continuous">
      <Real unit="m" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="2" description="Forward speed" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" min="0" max="40.0" start="5.555555555555555"/>
    </ScalarVariable>
    <ScalarVariable name="frame.mass" valueReference="100" description="Scooter frame mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.1" max="500.0" start="10.741"/>
    </ScalarVariable>
    <ScalarVariable name="rider.mass" valueReference="101" description="Standing rider mass (rigid with the frame)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.1" max="500.0" start="71.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.mass" valueReference="102" description="Mass of each wheel (point mass)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.01" max="50.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="geometry.wheelbase" valueReference="103" description="Distance between the wheel centres" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.2" max="5.0" start="1.083"/>
    </ScalarVariable>
    <ScalarVariable name="body.x_cg" valueReference="104" description="Longitudinal position of the main body&apos;s centre of gravity (x forward, origin midway between the wheels)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2.5" max="2.5" start="0.0198"/>
    </ScalarVariable>
    <ScalarVariable name="body.z_cg" valueReference="105" description="Height of the main body&apos;s centre of gravity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="3.0" start="0.6726"/>
    </ScalarVariable>
    <ScalarVariable name="body.I_pitch" valueReference="106" description="Pitch inertia of frame + rider about their common centre of gravity (project estimate)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.001" max="10000.0" start="17.2"/>
    </ScalarVariable>
    <ScalarVariable name="fork.alpha0" valueReference="107" description="Steering column angle from vertical (project estimate)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5" max="1.5" start="0.2617993877991494"/>
    </ScalarVariable>
    <ScalarVariable name="tire.k" valueReference="108" description="Tyre-road contact stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="10.0" max="100000000.0" start="130000.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.d" valueReference="109" description="Tyre-road contact damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="100000.0" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.radius" valueReference="140" description="Tyre outer radius: wheel centre height above the road, arm of braking and accelerating forces (pneumatic tyre of the paper, 25 cm diameter)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="1.0" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.a_max" valueReference="141" description="Bound of the vehicle acceleration the rider feels: a faster change of speed is felt at this bound, the rest taken as an unfelt jump (logged as a warning)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.1" max="100.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.liftoff" valueReference="110" description="Tyres may leave the road (force max(0, F_c)); false = the paper&apos;s linear model" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.k" valueReference="111" description="Front suspension stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="100000000.0" start="240000.0"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.zeta" valueReference="112" description="Front suspension damping ratio (paper eq. 11)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="10.0" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="feet.x" valueReference="113" description="Feet point, longitudinal position (deck top)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-5.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="feet.z" valueReference="114" description="Feet point, height (deck top)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-5.0" max="5.0" start="0.025"/>
    </ScalarVariable>
    <ScalarVariable name="seat.x" valueReference="115" description="Seat point, longitudinal position" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-5.0" max="5.0" start="-0.25"/>
    </ScalarVariable>
    <ScalarVariable name="seat.z" valueReference="116" description="Seat point, height" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-5.0" max="5.0" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="hands.x" valueReference="117" description="Handlebar point, longitudinal position" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-5.0" max="5.0" start="0.45"/>
    </ScalarVariable>
    <ScalarVariable name="hands.z" valueReference="118" description="Handlebar point, height" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-5.0" max="5.0" start="1.194"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="119" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" max="50.0" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="road.phi0" valueReference="120" description="ISO 8608 road PSD Phi(Omega0) at Omega0 = 1 rad/m (AB 2e-6, BC 8e-6, CD 32e-6, DE 128e-6, EF 512e-6); 0 = flat built-in road" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" min="0" max="0.1" start="2e-6"/>
    </ScalarVariable>
    <ScalarVariable name="road.seed" valueReference="121" description="Seed of the road phases (ChaCha20): the same seed gives the same road everywhere" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2147483647" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="road.amplitude" valueReference="122" description="Amplitude convention: 1 = iso A_i = sqrt(2 Phi dOmega); 2 = paper eq. 18 A_i = sqrt(Phi dOmega/pi)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="road.length" valueReference="123" description="Road period: harmonics on the grid dOmega = 2 pi/length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="1000000000.0" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="road.omega_min" valueReference="124" description="Lowest angular spatial frequency of the road" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/m" min="1e-6" max="1000.0" start="0.06283185307179587"/>
    </ScalarVariable>
    <ScalarVariable name="road.omega_max" valueReference="125" description="Highest angular spatial frequency of the road" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/m" min="1e-6" max="1000.0" start="18.84955592153876"/>
    </ScalarVariable>
    <ScalarVariable name="road.waviness" valueReference="126" description="ISO 8608 waviness w in Phi = phi0 (Omega/Omega0)^-w" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="10.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="health.exposure" valueReference="127" description="Exposure duration for the health zone; 0 = the elapsed ride time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="health.lower_8h" valueReference="128" description="Lower bound of the ISO 2631-1 Annex B caution zone for 8 h" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.001" max="100.0" start="0.45"/>
    </ScalarVariable>
    <ScalarVariable name="health.upper_8h" valueReference="129" description="Upper bound of the ISO 2631-1 Annex B caution zone for 8 h" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.001" max="100.0" start="0.9"/>
    </ScalarVariable>
    <ScalarVariable name="health.equation" valueReference="130" description="Caution zone scaling with exposure: 1 = eq. B.1 (T^-1/2), 2 = eq. B.2 (T^-1/4)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver.step" valueReference="131" description="Fixed internal time step, aligned to absolute time; must divide 1 s" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-5" max="0.01" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="solver.sample_period" valueReference="139" description="Model Exchange: period of the sample clock (time events at which the hand-arm chain and the vehicle acceleration are updated); 0 for the longest halving of solver.step on which forward Euler is stable (0.5 ms with the defaults); longer periods cost implicit masters that restart at every event less" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="0.01" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="exposure.daily" valueReference="132" description="Riding time per day for the daily exposure (default 2 h)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="86400.0" start="7200.0"/>
    </ScalarVariable>
    <ScalarVariable name="exposure.wbv_a8_action" valueReference="133" description="Whole-body exposure action value A(8) (Directive 2002/44/EC)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.001" max="1000.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="exposure.wbv_a8_limit" valueReference="134" description="Whole-body exposure limit value A(8) (Directive 2002/44/EC)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.001" max="1000.0" start="1.15"/>
    </ScalarVariable>
    <ScalarVariable name="exposure.wbv_vdv_action" valueReference="135" description="Whole-body exposure action value VDV (Directive 2002/44/EC)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s1.75" min="0.001" max="1000.0" start="9.1"/>
    </ScalarVariable>
    <ScalarVariable name="exposure.wbv_vdv_limit" valueReference="136" description="Whole-body exposure limit value VDV (Directive 2002/44/EC)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s1.75" min="0.001" max="1000.0" start="21.0"/>
    </ScalarVariable>
    <ScalarVariable name="exposure.hav_action" valueReference="137" description="Hand-arm exposure action value A(8) (Directive 2002/44/EC)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.001" max="1000.0" start="2.5"/>
    </ScalarVariable>
    <ScalarVariable name="exposure.hav_limit" valueReference="138" description="Hand-arm exposure limit value A(8) (Directive 2002/44/EC)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.001" max="1000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.d" valueReference="300" description="Front suspension damping 2 zeta sqrt(k M/2) (paper eq. 11)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="body.mass" valueReference="301" description="Main body mass, frame + rider" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="feet.a_z" valueReference="500" description="Vertical acceleration at the feet (unweighted)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="feet.a_x" valueReference="501" description="Longitudinal acceleration at the feet (unweighted)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="seat.a_z" valueReference="502" description="Vertical acceleration at the seat (unweighted)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="seat.a_x" valueReference="503" description="Longitudinal acceleration at the seat (unweighted)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="hands.a_z" valueReference="504" description="Vertical acceleration at the handlebar (unweighted)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="hands.a_x" valueReference="505" description="Longitudinal acceleration at the handlebar (unweighted)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="feet.awz" valueReference="510" description="Wk-weighted vertical acceleration at the feet" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="feet.awx" valueReference="511" description="Wd-weighted longitudinal acceleration at the feet" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="feet.awz_rms" valueReference="512" description="r.m.s. of feet.awz since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="feet.awx_rms" valueReference="513" description="r.m.s. of feet.awx since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="feet.a_v" valueReference="514" description="Total value sqrt(awx_rms^2 + awz_rms^2) at the feet" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="feet.vdv_z" valueReference="515" description="Vibration dose value of feet.awz" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s1.75"/>
    </ScalarVariable>
    <ScalarVariable name="feet.vdv_x" valueReference="516" description="Vibration dose value of feet.awx" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s1.75"/>
    </ScalarVariable>
    <ScalarVariable name="feet.mtvv_z" valueReference="517" description="Maximum 1 s running r.m.s. of feet.awz" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="feet.mtvv_x" valueReference="518" description="Maximum 1 s running r.m.s. of feet.awx" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="feet.crest_z" valueReference="519" description="Crest factor of feet.awz" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="feet.crest_x" valueReference="520" description="Crest factor of feet.awx" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="seat.awz" valueReference="530" description="Wk-weighted vertical acceleration at the seat" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="seat.awx" valueReference="531" description="Wd-weighted longitudinal acceleration at the seat" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="seat.awz_rms" valueReference="532" description="r.m.s. of seat.awz since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="seat.awx_rms" valueReference="533" description="r.m.s. of seat.awx since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="seat.a_v" valueReference="534" description="Total value sqrt(awx_rms^2 + awz_rms^2) at the seat" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="seat.vdv_z" valueReference="535" description="Vibration dose value of seat.awz" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s1.75"/>
    </ScalarVariable>
    <ScalarVariable name="seat.vdv_x" valueReference="536" description="Vibration dose value of seat.awx" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s1.75"/>
    </ScalarVariable>
    <ScalarVariable name="seat.mtvv_z" valueReference="537" description="Maximum 1 s running r.m.s. of seat.awz" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="seat.mtvv_x" valueReference="538" description="Maximum 1 s running r.m.s. of seat.awx" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="seat.crest_z" valueReference="539" description="Crest factor of seat.awz" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="seat.crest_x" valueReference="540" description="Crest factor of seat.awx" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.index" valueReference="550" description="Comfort index = feet.a_v" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.category" valueReference="551" description="ISO 2631-1 Annex C: 0 not uncomfortable, 1 a little, 2 fairly, 3 uncomfortable, 4 very, 5 extremely uncomfortable (highest band reached)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="health.index" valueReference="552" description="Health index max(feet.awz_rms, 1.4 feet.awx_rms) (applied at the feet of a standing rider)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="health.zone" valueReference="553" description="ISO 2631-1 Annex B caution zone: 0 below, 1 inside, 2 above" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="health.lower" valueReference="554" description="Lower bound of the caution zone for the exposure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="health.upper" valueReference="555" description="Upper bound of the caution zone for the exposure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.z" valueReference="560" description="Main body vertical displacement from static equilibrium" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.pitch" valueReference="561" description="Main body pitch, nose up" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="body.vz" valueReference="562" description="Main body vertical velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.pitch_rate" valueReference="563" description="Main body pitch rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_front.z" valueReference="564" description="Front wheel vertical displacement from static equilibrium" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_front.vz" valueReference="565" description="Front wheel vertical velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="tire.front_force" valueReference="566" description="Front tyre contact force, compression positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire.rear_force" valueReference="567" description="Rear tyre contact force, compression positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire.front_contact" valueReference="568" description="Front tyre on the road (linear contact force &gt; 0)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="tire.rear_contact" valueReference="569" description="Rear tyre on the road (linear contact force &gt; 0)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="suspension.force" valueReference="570" description="Front suspension force (vertical component), tension positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="fork.horizontal_force" valueReference="571" description="Horizontal fork force F_s tan(alpha0) (paper eq. 8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="distance" valueReference="572" description="Distance travelled" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road.front" valueReference="573" description="Road height under the front wheel (built-in + external)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road.rear" valueReference="574" description="Road height under the rear wheel (the front wheel&apos;s road one wheelbase later)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.a_x" valueReference="575" description="The vehicle&apos;s own longitudinal acceleration over the last step (from the speed input&apos;s derivative and changes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="hands.ahw_x" valueReference="580" description="Wh-weighted longitudinal acceleration at the handlebar (ISO 5349-1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="hands.ahw_z" valueReference="581" description="Wh-weighted vertical acceleration at the handlebar (ISO 5349-1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="hands.ahw_x_rms" valueReference="582" description="r.m.s. of hands.ahw_x since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="hands.ahw_z_rms" valueReference="583" description="r.m.s. of hands.ahw_z since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="hands.a_hv" valueReference="584" description="Vibration total value sqrt(ahw_x_rms^2 + ahw_z_rms^2) over the modelled axes (x, z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="exposure.wbv_a8" valueReference="590" description="Whole-body daily exposure A(8) = max(1.4 feet.awx_rms, feet.awz_rms) sqrt(exposure.daily/8 h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="exposure.wbv_vdv" valueReference="591" description="Whole-body daily VDV = max(1.4 feet.vdv_x, feet.vdv_z) (exposure.daily/T)^(1/4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s1.75"/>
    </ScalarVariable>
    <ScalarVariable name="exposure.hav_a8" valueReference="592" description="Hand-arm daily exposure A(8) = hands.a_hv sqrt(exposure.daily/8 h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="exposure.wbv_zone" valueReference="593" description="Whole body: 0 below the action value, 1 from action to limit, 2 above the limit value (worse of A(8) and VDV)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="exposure.hav_zone" valueReference="594" description="Hand-arm: 0 below the action value, 1 from action to limit, 2 above the limit value" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="exposure.wbv_time_to_action" valueReference="595" description="Riding time per day that reaches the whole-body action value (1e9 s if never)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="exposure.wbv_time_to_limit" valueReference="596" description="Riding time per day that reaches the whole-body limit value (1e9 s if never)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="exposure.hav_time_to_action" valueReference="597" description="Riding time per day that reaches the hand-arm action value (1e9 s if never)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="exposure.hav_time_to_limit" valueReference="598" description="Riding time per day that reaches the hand-arm limit value (1e9 s if never)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="filter.wk_heave[1]" valueReference="600" description="Wk filter of the body heave acceleration, state 1 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="filter.wk_heave[2]" valueReference="601" description="Wk filter of the body heave acceleration, state 2 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="filter.wk_heave[3]" valueReference="602" description="Wk filter of the body heave acceleration, state 3 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="filter.wk_heave[4]" valueReference="603" description="Wk filter of the body heave acceleration, state 4 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="filter.wk_heave[5]" valueReference="604" description="Wk filter of the body heave acceleration, state 5 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="filter.wk_heave[6]" valueReference="605" description="Wk filter of the body heave acceleration, state 6 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="filter.wk_heave[7]" valueReference="606" description="Wk filter of the body heave acceleration, state 7 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="filter.wk_heave[8]" valueReference="607" description="Wk filter of the body heave acceleration, state 8 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="filter.wk_pitch[1]" valueReference="610" description="Wk filter of the body pitch acceleration, state 1 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="filter.wk_pitch[2]" valueReference="611" description="Wk filter of the body pitch acceleration, state 2 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="filter.wk_pitch[3]" valueReference="612" description="Wk filter of the body pitch acceleration, state 3 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="filter.wk_pitch[4]" valueReference="613" description="Wk filter of the body pitch acceleration, state 4 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="filter.wk_pitch[5]" valueReference="614" description="Wk filter of the body pitch acceleration, state 5 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="filter.wk_pitch[6]" valueReference="615" description="Wk filter of the body pitch acceleration, state 6 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="filter.wk_pitch[7]" valueReference="616" description="Wk filter of the body pitch acceleration, state 7 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="filter.wk_pitch[8]" valueReference="617" description="Wk filter of the body pitch acceleration, state 8 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="filter.wd_pitch[1]" valueReference="620" description="Wd filter of the body pitch acceleration, state 1 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="filter.wd_pitch[2]" valueReference="621" description="Wd filter of the body pitch acceleration, state 2 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="filter.wd_pitch[3]" valueReference="622" description="Wd filter of the body pitch acceleration, state 3 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="filter.wd_pitch[4]" valueReference="623" description="Wd filter of the body pitch acceleration, state 4 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="filter.wd_pitch[5]" valueReference="624" description="Wd filter of the body pitch acceleration, state 5 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="filter.wd_pitch[6]" valueReference="625" description="Wd filter of the body pitch acceleration, state 6 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="feet.awz_int2" valueReference="630" description="Integral of feet.awz^2 since the start (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m2/s3"/>
    </ScalarVariable>
    <ScalarVariable name="feet.awx_int2" valueReference="631" description="Integral of feet.awx^2 since the start (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m2/s3"/>
    </ScalarVariable>
    <ScalarVariable name="seat.awz_int2" valueReference="632" description="Integral of seat.awz^2 since the start (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m2/s3"/>
    </ScalarVariable>
    <ScalarVariable name="seat.awx_int2" valueReference="633" description="Integral of seat.awx^2 since the start (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m2/s3"/>
    </ScalarVariable>
    <ScalarVariable name="feet.awz_int4" valueReference="640" description="Integral of feet.awz^4 since the start (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m4/s7"/>
    </ScalarVariable>
    <ScalarVariable name="feet.awx_int4" valueReference="641" description="Integral of feet.awx^4 since the start (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m4/s7"/>
    </ScalarVariable>
    <ScalarVariable name="seat.awz_int4" valueReference="642" description="Integral of seat.awz^4 since the start (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m4/s7"/>
    </ScalarVariable>
    <ScalarVariable name="seat.awx_int4" valueReference="643" description="Integral of seat.awx^4 since the start (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m4/s7"/>
    </ScalarVariable>
    <ScalarVariable name="filter.wd_accel[1]" valueReference="660" description="Wd filter of the vehicle acceleration, state 1 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="filter.wd_accel[2]" valueReference="661" description="Wd filter of the vehicle acceleration, state 2 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="filter.wd_accel[3]" valueReference="662" description="Wd filter of the vehicle acceleration, state 3 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="filter.wd_accel[4]" valueReference="663" description="Wd filter of the vehicle acceleration, state 4 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="filter.wd_accel[5]" valueReference="664" description="Wd filter of the vehicle acceleration, state 5 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="filter.wd_accel[6]" valueReference="665" description="Wd filter of the vehicle acceleration, state 6 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="tire.front_indicator" valueReference="650" description="Event indicator of the front tyre in Model Exchange: its linear contact force (negative off the road) with tire.liftoff, its static preload without" causality="local" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire.rear_indicator" valueReference="651" description="Event indicator of the rear tyre in Model Exchange: its linear contact force (negative off the road) with tire.liftoff, its static preload without" causality="local" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="der(body.z)" valueReference="700" description="Time derivative of body.z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="81"/>
    </ScalarVariable>
    <ScalarVariable name="der(body.pitch)" valueReference="701" description="Time derivative of body.pitch" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="82"/>
    </ScalarVariable>
    <ScalarVariable name="der(wheel_front.z)" valueReference="702" description="Time derivative of wheel_front.z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="85"/>
    </ScalarVariable>
    <ScalarVariable name="der(body.vz)" valueReference="703" description="Time derivative of body.vz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="83"/>
    </ScalarVariable>
    <ScalarVariable name="der(body.pitch_rate)" valueReference="704" description="Time derivative of body.pitch_rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="84"/>
    </ScalarVariable>
    <ScalarVariable name="der(wheel_front.vz)" valueReference="705" description="Time derivative of wheel_front.vz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="86"/>
    </ScalarVariable>
    <ScalarVariable name="der(filter.wk_heave[1])" valueReference="706" description="Time derivative of filter.wk_heave[1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s3" derivative="111"/>
    </ScalarVariable>
    <ScalarVariable name="der(filter.wk_heave[2])" valueReference="707" description="Time derivative of filter.wk_heave[2]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s3" derivative="112"/>
    </ScalarVariable>
    <ScalarVariable name="der(filter.wk_heave[3])" valueReference="708" description="Time derivative of filter.wk_heave[3]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s3" derivative="113"/>
    </ScalarVariable>
    <ScalarVariable name="der(filter.wk_heave[4])" valueReference="709" description="Time derivative of filter.wk_heave[4]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s3" derivative="114"/>
    </ScalarVariable>
    <ScalarVariable name="der(filter.wk_heave[5])" valueReference="710" description="Time derivative of filter.wk_heave[5]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s3" derivative="115"/>
    </ScalarVariable>
    <ScalarVariable name="der(filter.wk_heave[6])" valueReference="711" description="Time derivative of filter.wk_heave[6]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s3" derivative="116"/>
    </ScalarVariable>
    <ScalarVariable name="der(filter.wk_heave[7])" valueReference="712" description="Time derivative of filter.wk_heave[7]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s3" derivative="117"/>
    </ScalarVariable>
    <ScalarVariable name="der(filter.wk_heave[8])" valueReference="713" description="Time derivative of filter.wk_heave[8]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s3" derivative="118"/>
    </ScalarVariable>
    <ScalarVariable name="der(filter.wk_pitch[1])" valueReference="714" description="Time derivative of filter.wk_pitch[1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s3" derivative="119"/>
    </ScalarVariable>
    <ScalarVariable name="der(filter.wk_pitch[2])" valueReference="715" description="Time derivative of filter.wk_pitch[2]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s3" derivative="120"/>
    </ScalarVariable>
    <ScalarVariable name="der(filter.wk_pitch[3])" valueReference="716" description="Time derivative of filter.wk_pitch[3]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s3" derivative="121"/>
    </ScalarVariable>
    <ScalarVariable name="der(filter.wk_pitch[4])" valueReference="717" description="Time derivative of filter.wk_pitch[4]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s3" derivative="122"/>
    </ScalarVariable>
    <ScalarVariable name="der(filter.wk_pitch[5])" valueReference="718" description="Time derivative of filter.wk_pitch[5]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s3" derivative="123"/>
    </ScalarVariable>
    <ScalarVariable name="der(filter.wk_pitch[6])" valueReference="719" description="Time derivative of filter.wk_pitch[6]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s3" derivative="124"/>
    </ScalarVariable>
    <ScalarVariable name="der(filter.wk_pitch[7])" valueReference="720" description="Time derivative of filter.wk_pitch[7]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s3" derivative="125"/>
    </ScalarVariable>
    <ScalarVariable name="der(filter.wk_pitch[8])" valueReference="721" description="Time derivative of filter.wk_pitch[8]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s3" derivative="126"/>
    </ScalarVariable>
    <ScalarVariable name="der(filter.wd_pitch[1])" valueReference="722" description="Time derivative of filter.wd_pitch[1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s3" derivative="127"/>
    </ScalarVariable>
    <ScalarVariable name="der(filter.wd_pitch[2])" valueReference="723" description="Time derivative of filter.wd_pitch[2]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s3" derivative="128"/>
    </ScalarVariable>
    <ScalarVariable name="der(filter.wd_pitch[3])" valueReference="724" description="Time derivative of filter.wd_pitch[3]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s3" derivative="129"/>
    </ScalarVariable>
    <ScalarVariable name="der(filter.wd_pitch[4])" valueReference="725" description="Time derivative of filter.wd_pitch[4]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s3" derivative="130"/>
    </ScalarVariable>
    <ScalarVariable name="der(filter.wd_pitch[5])" valueReference="726" description="Time derivative of filter.wd_pitch[5]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s3" derivative="131"/>
    </ScalarVariable>
    <ScalarVariable name="der(filter.wd_pitch[6])" valueReference="727" description="Time derivative of filter.wd_pitch[6]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s3" derivative="132"/>
    </ScalarVariable>
    <ScalarVariable name="der(feet.awz_int2)" valueReference="728" description="Time derivative of feet.awz_int2" causality="local" variability="continuous" initial="calculated">
      <Real unit="m2/s4" derivative="133"/>
    </ScalarVariable>
    <ScalarVariable name="der(feet.awx_int2)" valueReference="729" description="Time derivative of feet.awx_int2" causality="local" variability="continuous" initial="calculated">
      <Real unit="m2/s4" derivative="134"/>
    </ScalarVariable>
    <ScalarVariable name="der(seat.awz_int2)" valueReference="730" description="Time derivative of seat.awz_int2" causality="local" variability="continuous" initial="calculated">
      <Real unit="m2/s4" derivative="135"/>
    </ScalarVariable>
    <ScalarVariable name="der(seat.awx_int2)" valueReference="731" description="Time derivative of seat.awx_int2" causality="local" variability="continuous" initial="calculated">
      <Real unit="m2/s4" derivative="136"/>
    </ScalarVariable>
    <ScalarVariable name="der(feet.awz_int4)" valueReference="732" description="Time derivative of feet.awz_int4" causality="local" variability="continuous" initial="calculated">
      <Real unit="m4/s8" derivative="137"/>
    </ScalarVariable>
    <ScalarVariable name="der(feet.awx_int4)" valueReference="733" description="Time derivative of feet.awx_int4" causality="local" variability="continuous" initial="calculated">
      <Real unit="m4/s8" derivative="138"/>
    </ScalarVariable>
    <ScalarVariable name="der(seat.awz_int4)" valueReference="734" description="Time derivative of seat.awz_int4" causality="local" variability="continuous" initial="calculated">
      <Real unit="m4/s8" derivative="139"/>
    </ScalarVariable>
    <ScalarVariable name="der(seat.awx_int4)" valueReference="735" description="Time derivative of seat.awx_int4" causality="local" variability="continuous" initial="calculated">
      <Real unit="m4/s8" derivative="140"/>
    </ScalarVariable>
    <ScalarVariable name="der(distance)" valueReference="736" description="Time derivative of distance" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="93"/>
    </ScalarVariable>
    <ScalarVariable name="der(filter.wd_accel[1])" valueReference="737" description="Time derivative of filter.wd_accel[1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s3" derivative="141"/>
    </ScalarVariable>
    <ScalarVariable name="der(filter.wd_accel[2])" valueReference="738" description="Time derivative of filter.wd_accel[2]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s3" derivative="142"/>
    </ScalarVariable>
    <ScalarVariable name="der(filter.wd_accel[3])" valueReference="739" description="Time derivative of filter.wd_accel[3]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s3" derivative="143"/>
    </ScalarVariable>
    <ScalarVariable name="der(filter.wd_accel[4])" valueReference="740" description="Time derivative of filter.wd_accel[4]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s3" derivative="144"/>
    </ScalarVariable>
    <ScalarVariable name="der(filter.wd_accel[5])" valueReference="741" description="Time derivative of filter.wd_accel[5]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s3" derivative="145"/>
    </ScalarVariable>
    <ScalarVariable name="der(filter.wd_accel[6])" valueReference="742" description="Time derivative of filter.wd_accel[6]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s3" derivative="146"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="47" dependencies="2 81 82 85 83 84 86 93"/>
      <Unknown index="48" dependencies="2 81 82 85 83 84 86 93"/>
      <Unknown index="49" dependencies="2 81 82 85 83 84 86 93"/>
      <Unknown index="50" dependencies="2 81 82 85 83 84 86 93"/>
      <Unknown index="51" dependencies="2 81 82 85 83 84 86 93"/>
      <Unknown index="52" dependencies="2 81 82 85 83 84 86 93"/>
      <Unknown index="53" dependencies="111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="54" dependencies="111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="55" dependencies="111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="56" dependencies="111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="57" dependencies="111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="58" dependencies="111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="59" dependencies="111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="60" dependencies="111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="61" dependencies="111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="62" dependencies="111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="63" dependencies="111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="64" dependencies="111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="65" dependencies="111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="66" dependencies="111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="67" dependencies="111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="68" dependencies="111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="69" dependencies="111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="70" dependencies="111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="71" dependencies="111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="72" dependencies="111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="73" dependencies="111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="74" dependencies="111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="75" dependencies="111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="76" dependencies="111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="77" dependencies="111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="78" dependencies="111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="79" dependencies="111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="80" dependencies="111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="81" dependencies="81 82 85 83 84 86 93"/>
      <Unknown index="82" dependencies="81 82 85 83 84 86 93"/>
      <Unknown index="83" dependencies="81 82 85 83 84 86 93"/>
      <Unknown index="84" dependencies="81 82 85 83 84 86 93"/>
      <Unknown index="85" dependencies="81 82 85 83 84 86 93"/>
      <Unknown index="86" dependencies="81 82 85 83 84 86 93"/>
      <Unknown index="87" dependencies="1 2 81 82 85 83 84 86 93"/>
      <Unknown index="88" dependencies="2 81 82 85 83 84 86 93"/>
      <Unknown index="89" dependencies="1 2 81 82 85 83 84 86 93"/>
      <Unknown index="90" dependencies="2 81 82 85 83 84 86 93"/>
      <Unknown index="91" dependencies="81 82 85 83 84 86 93"/>
      <Unknown index="92" dependencies="81 82 85 83 84 86 93"/>
      <Unknown index="93" dependencies="93"/>
      <Unknown index="94" dependencies="1 81 82 85 83 84 86 93"/>
      <Unknown index="95" dependencies="81 82 85 83 84 86 93"/>
      <Unknown index="96" dependencies="81 82 85 83 84 86 93"/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
    </Outputs>
    <Derivatives>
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
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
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
      <Unknown index="93" dependencies=""/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
