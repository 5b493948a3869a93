<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="escooter" instantiationToken="{9f8feaad-00f4-cd9d-f653-66ddf241e5da}" description="E-scooter ride vibration (Cano-Moreno et al. 2021): 3-DOF frame+rider, front suspension, tyres with lift-off, built-in ISO 8608 road, ISO 2631-1 comfort and health evaluation" version="0.1.0" generationTool="escooter-fmu 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="escooter" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="false" canSerializeFMUState="false" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="true" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="escooter" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
  <TypeDefinitions>
    <Float64Type name="s" unit="s"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="m/s (km/h)" unit="m/s" displayUnit="km/h"/>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="kg.m2" unit="kg.m2"/>
    <Float64Type name="rad (deg)" unit="rad" displayUnit="deg"/>
    <Float64Type name="N/m" unit="N/m"/>
    <Float64Type name="N.s/m" unit="N.s/m"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="1" unit="1"/>
    <Float64Type name="m3" unit="m3"/>
    <Float64Type name="rad/m" unit="rad/m"/>
    <Float64Type name="m/s1.75" unit="m/s1.75"/>
    <Float64Type name="rad" unit="rad"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="rad/s" unit="rad/s"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="rad/s2" unit="rad/s2"/>
    <Float64Type name="m2/s3" unit="m2/s3"/>
    <Float64Type name="m4/s7" unit="m4/s7"/>
    <Float64Type name="m/s3" unit="m/s3"/>
    <Float64Type name="rad/s3" unit="rad/s3"/>
    <Float64Type name="m2/s4" unit="m2/s4"/>
    <Float64Type name="m4/s8" unit="m4/s8"/>
    <EnumerationType name="AmplitudeConvention" description="Amplitude convention of the built-in road">
      <Item name="iso" value="1" description="A_i = sqrt(2 Phi dOmega): the profile&apos;s one-sided PSD is Phi"/>
      <Item name="paper" value="2" description="A_i = sqrt(Phi dOmega/pi), the paper&apos;s eq. 18 as printed"/>
    </EnumerationType>
    <EnumerationType name="HealthEquation" description="ISO 2631-1 Annex B scaling of the caution zone with exposure">
      <Item name="B1" value="1" description="Eq. B.1: a_w T^(1/2) constant"/>
      <Item name="B2" value="2" description="Eq. B.2: a_w T^(1/4) constant"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Lifecycle calls: instantiation, initialisation, reset, termination"/>
    <Category name="logStatusWarning" description="Calls that returned fmi3Warning"/>
    <Category name="logStatusDiscard" description="Calls whose values were rejected (fmi3Discard)"/>
    <Category name="logStatusError" description="Calls that failed (fmi3Error): illegal call sequences, bad arguments"/>
    <Category name="logStatusFatal" description="Internal faults (fmi3Fatal)"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="180" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="road_height" valueReference="1" description="External road elevation under the front wheel, added to the built-in road" causality="input" variability="continuous" declaredType="m" min="-10.0" max="10.0" start="0.0"/>
    <Float64 name="speed" valueReference="2" description="Forward speed" causality="input" variability="continuous" declaredType="m/s (km/h)" min="0" max="40.0" start="5.555555555555555"/>
    <Float64 name="frame.mass" valueReference="100" description="Scooter frame mass" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="0.1" max="500.0" start="10.741"/>
    <Float64 name="rider.mass" valueReference="101" description="Standing rider mass (rigid with the frame)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="0.1" max="500.0" start="71.0"/>
    <Float64 name="tire.mass" valueReference="102" description="Mass of each wheel (point mass)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="0.01" max="50.0" start="1.0"/>
    <Float64 name="geometry.wheelbase" valueReference="103" description="Distance between the wheel centres" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0.2" max="5.0" start="1.083"/>
    <Float64 name="body.x_cg" valueReference="104" description="Longitudinal position of the main body&apos;s centre of gravity (x forward, origin midway between the wheels)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="-2.5" max="2.5" start="0.0198"/>
    <Float64 name="body.z_cg" valueReference="105" description="Height of the main body&apos;s centre of gravity" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="-1.0" max="3.0" start="0.6726"/>
    <Float64 name="body.I_pitch" valueReference="106" description="Pitch inertia of frame + rider about their common centre of gravity (project estimate)" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="0.001" max="10000.0" start="17.2"/>
    <Float64 name="fork.alpha0" valueReference="107" description="Steering column angle from vertical (project estimate)" causality="parameter" variability="fixed" initial="exact" declaredType="rad (deg)" min="-1.5" max="1.5" start="0.2617993877991494"/>
    <Float64 name="tire.k" valueReference="108" description="Tyre-road contact stiffness" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="10.0" max="100000000.0" start="130000.0"/>
    <Float64 name="tire.d" valueReference="109" description="Tyre-road contact damping" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" min="0" max="100000.0" start="100.0"/>
    <Float64 name="tire.radius" valueReference="140" description="Tyre outer radius: wheel centre height above the road, arm of braking and accelerating forces (pneumatic tyre of the paper, 25 cm diameter)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0.01" max="1.0" start="0.125"/>
    <Float64 name="vehicle.a_max" valueReference="141" description="Bound of the vehicle acceleration the rider feels: a faster change of speed is felt at this bound, the rest taken as an unfelt jump (logged as a warning)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s2" min="0.1" max="100.0" start="10.0"/>
    <Boolean name="tire.liftoff" valueReference="110" description="Tyres may leave the road (force max(0, F_c)); false = the paper&apos;s linear model" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="suspension.k" valueReference="111" description="Front suspension stiffness" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="1.0" max="100000000.0" start="240000.0"/>
    <Float64 name="suspension.zeta" valueReference="112" description="Front suspension damping ratio (paper eq. 11)" causality="parameter" variability="fixed" initial="exact" declaredType="1" min="0" max="10.0" start="0.25"/>
    <Float64 name="feet.x" valueReference="113" description="Feet point, longitudinal position (deck top)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="-5.0" max="5.0" start="0.0"/>
    <Float64 name="feet.z" valueReference="114" description="Feet point, height (deck top)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="-5.0" max="5.0" start="0.025"/>
    <Float64 name="seat.x" valueReference="115" description="Seat point, longitudinal position" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="-5.0" max="5.0" start="-0.25"/>
    <Float64 name="seat.z" valueReference="116" description="Seat point, height" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="-5.0" max="5.0" start="0.6"/>
    <Float64 name="hands.x" valueReference="117" description="Handlebar point, longitudinal position" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="-5.0" max="5.0" start="0.45"/>
    <Float64 name="hands.z" valueReference="118" description="Handlebar point, height" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="-5.0" max="5.0" start="1.194"/>
    <Float64 name="g" valueReference="119" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact" declaredType="m/s2" min="0" max="50.0" start="9.81"/>
    <Float64 name="road.phi0" valueReference="120" description="ISO 8608 road PSD Phi(Omega0) at Omega0 = 1 rad/m (AB 2e-6, BC 8e-6, CD 32e-6, DE 128e-6, EF 512e-6); 0 = flat built-in road" causality="parameter" variability="fixed" initial="exact" declaredType="m3" min="0" max="0.1" start="2e-6"/>
    <Int32 name="road.seed" valueReference="121" description="Seed of the road phases (ChaCha20): the same seed gives the same road everywhere" causality="parameter" variability="fixed" initial="exact" min="0" max="2147483647" start="1"/>
    <Enumeration name="road.amplitude" valueReference="122" description="Amplitude convention: 1 = iso A_i = sqrt(2 Phi dOmega); 2 = paper eq. 18 A_i = sqrt(Phi dOmega/pi)" causality="parameter" variability="fixed" initial="exact" declaredType="AmplitudeConvention" start="1"/>
    <Float64 name="road.length" valueReference="123" description="Road period: harmonics on the grid dOmega = 2 pi/length" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0.01" max="1000000000.0" start="1000.0"/>
    <Float64 name="road.omega_min" valueReference="124" description="Lowest angular spatial frequency of the road" causality="parameter" variability="fixed" initial="exact" declaredType="rad/m" min="1e-6" max="1000.0" start="0.06283185307179587"/>
    <Float64 name="road.omega_max" valueReference="125" description="Highest angular spatial frequency of the road" causality="parameter" variability="fixed" initial="exact" declaredType="rad/m" min="1e-6" max="1000.0" start="18.84955592153876"/>
    <Float64 name="road.waviness" valueReference="126" description="ISO 8608 waviness w in Phi = phi0 (Omega/Omega0)^-w" causality="parameter" variability="fixed" initial="exact" declaredType="1" min="0" max="10.0" start="2.0"/>
    <Float64 name="health.exposure" valueReference="127" description="Exposure duration for the health zone; 0 = the elapsed ride time" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="0" max="1000000.0" start="0.0"/>
    <Float64 name="health.lower_8h" valueReference="128" description="Lower bound of the ISO 2631-1 Annex B caution zone for 8 h" causality="parameter" variability="fixed" initial="exact" declaredType="m/s2" min="0.001" max="100.0" start="0.45"/>
    <Float64 name="health.upper_8h" valueReference="129" description="Upper bound of the ISO 2631-1 Annex B caution zone for 8 h" causality="parameter" variability="fixed" initial="exact" declaredType="m/s2" min="0.001" max="100.0" start="0.9"/>
    <Enumeration name="health.equation" valueReference="130" description="Caution zone scaling with exposure: 1 = eq. B.1 (T^-1/2), 2 = eq. B.2 (T^-1/4)" causality="parameter" variability="fixed" initial="exact" declaredType="HealthEquation" start="1"/>
    <Float64 name="solver.step" valueReference="131" description="Fixed internal time step, aligned to absolute time; must divide 1 s" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="1e-5" max="0.01" start="0.002"/>
    <Float64 name="solver.sample_period" valueReference="139" description="Model Exchange: period of the sample clock (time events at which the hand-arm chain and the vehicle acceleration are updated); 0 for the longest halving of solver.step on which forward Euler is stable (0.5 ms with the defaults); longer periods cost implicit masters that restart at every event less" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="0" max="0.01" start="0.0"/>
    <Float64 name="exposure.daily" valueReference="132" description="Riding time per day for the daily exposure (default 2 h)" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="0" max="86400.0" start="7200.0"/>
    <Float64 name="exposure.wbv_a8_action" valueReference="133" description="Whole-body exposure action value A(8) (Directive 2002/44/EC)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s2" min="0.001" max="1000.0" start="0.5"/>
    <Float64 name="exposure.wbv_a8_limit" valueReference="134" description="Whole-body exposure limit value A(8) (Directive 2002/44/EC)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s2" min="0.001" max="1000.0" start="1.15"/>
    <Float64 name="exposure.wbv_vdv_action" valueReference="135" description="Whole-body exposure action value VDV (Directive 2002/44/EC)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s1.75" min="0.001" max="1000.0" start="9.1"/>
    <Float64 name="exposure.wbv_vdv_limit" valueReference="136" description="Whole-body exposure limit value VDV (Directive 2002/44/EC)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s1.75" min="0.001" max="1000.0" start="21.0"/>
    <Float64 name="exposure.hav_action" valueReference="137" description="Hand-arm exposure action value A(8) (Directive 2002/44/EC)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s2" min="0.001" max="1000.0" start="2.5"/>
    <Float64 name="exposure.hav_limit" valueReference="138" description="Hand-arm exposure limit value A(8) (Directive 2002/44/EC)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s2" min="0.001" max="1000.0" start="5.0"/>
    <Float64 name="suspension.d" valueReference="300" description="Front suspension damping 2 zeta sqrt(k M/2) (paper eq. 11)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N.s/m"/>
    <Float64 name="body.mass" valueReference="301" description="Main body mass, frame + rider" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="kg"/>
    <Float64 name="feet.a_z" valueReference="500" description="Vertical acceleration at the feet (unweighted)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="feet.a_x" valueReference="501" description="Longitudinal acceleration at the feet (unweighted)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="seat.a_z" valueReference="502" description="Vertical acceleration at the seat (unweighted)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="seat.a_x" valueReference="503" description="Longitudinal acceleration at the seat (unweighted)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="hands.a_z" valueReference="504" description="Vertical acceleration at the handlebar (unweighted)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="hands.a_x" valueReference="505" description="Longitudinal acceleration at the handlebar (unweighted)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="feet.awz" valueReference="510" description="Wk-weighted vertical acceleration at the feet" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="feet.awx" valueReference="511" description="Wd-weighted longitudinal acceleration at the feet" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="feet.awz_rms" valueReference="512" description="r.m.s. of feet.awz since the start" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="feet.awx_rms" valueReference="513" description="r.m.s. of feet.awx since the start" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="feet.a_v" valueReference="514" description="Total value sqrt(awx_rms^2 + awz_rms^2) at the feet" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="feet.vdv_z" valueReference="515" description="Vibration dose value of feet.awz" causality="output" variability="continuous" initial="calculated" declaredType="m/s1.75"/>
    <Float64 name="feet.vdv_x" valueReference="516" description="Vibration dose value of feet.awx" causality="output" variability="continuous" initial="calculated" declaredType="m/s1.75"/>
    <Float64 name="feet.mtvv_z" valueReference="517" description="Maximum 1 s running r.m.s. of feet.awz" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="feet.mtvv_x" valueReference="518" description="Maximum 1 s running r.m.s. of feet.awx" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="feet.crest_z" valueReference="519" description="Crest factor of feet.awz" causality="output" variability="continuous" initial="calculated" declaredType="1"/>
    <Float64 name="feet.crest_x" valueReference="520" description="Crest factor of feet.awx" causality="output" variability="continuous" initial="calculated" declaredType="1"/>
    <Float64 name="seat.awz" valueReference="530" description="Wk-weighted vertical acceleration at the seat" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="seat.awx" valueReference="531" description="Wd-weighted longitudinal acceleration at the seat" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="seat.awz_rms" valueReference="532" description="r.m.s. of seat.awz since the start" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="seat.awx_rms" valueReference="533" description="r.m.s. of seat.awx since the start" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="seat.a_v" valueReference="534" description="Total value sqrt(awx_rms^2 + awz_rms^2) at the seat" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="seat.vdv_z" valueReference="535" description="Vibration dose value of seat.awz" causality="output" variability="continuous" initial="calculated" declaredType="m/s1.75"/>
    <Float64 name="seat.vdv_x" valueReference="536" description="Vibration dose value of seat.awx" causality="output" variability="continuous" initial="calculated" declaredType="m/s1.75"/>
    <Float64 name="seat.mtvv_z" valueReference="537" description="Maximum 1 s running r.m.s. of seat.awz" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="seat.mtvv_x" valueReference="538" description="Maximum 1 s running r.m.s. of seat.awx" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="seat.crest_z" valueReference="539" description="Crest factor of seat.awz" causality="output" variability="continuous" initial="calculated" declaredType="1"/>
    <Float64 name="seat.crest_x" valueReference="540" description="Crest factor of seat.awx" causality="output" variability="continuous" initial="calculated" declaredType="1"/>
    <Float64 name="comfort.index" valueReference="550" description="Comfort index = feet.a_v" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Int32 name="comfort.category" valueReference="551" description="ISO 2631-1 Annex C: 0 not uncomfortable, 1 a little, 2 fairly, 3 uncomfortable, 4 very, 5 extremely uncomfortable (highest band reached)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="health.index" valueReference="552" description="Health index max(feet.awz_rms, 1.4 feet.awx_rms) (applied at the feet of a standing rider)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Int32 name="health.zone" valueReference="553" description="ISO 2631-1 Annex B caution zone: 0 below, 1 inside, 2 above" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="health.lower" valueReference="554" description="Lower bound of the caution zone for the exposure" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="health.upper" valueReference="555" description="Upper bound of the caution zone for the exposure" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="body.z" valueReference="560" description="Main body vertical displacement from static equilibrium" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="body.pitch" valueReference="561" description="Main body pitch, nose up" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="body.vz" valueReference="562" description="Main body vertical velocity" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="body.pitch_rate" valueReference="563" description="Main body pitch rate" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="wheel_front.z" valueReference="564" description="Front wheel vertical displacement from static equilibrium" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="wheel_front.vz" valueReference="565" description="Front wheel vertical velocity" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="tire.front_force" valueReference="566" description="Front tyre contact force, compression positive" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="tire.rear_force" valueReference="567" description="Rear tyre contact force, compression positive" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Boolean name="tire.front_contact" valueReference="568" description="Front tyre on the road (linear contact force &gt; 0)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="tire.rear_contact" valueReference="569" description="Rear tyre on the road (linear contact force &gt; 0)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="suspension.force" valueReference="570" description="Front suspension force (vertical component), tension positive" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="fork.horizontal_force" valueReference="571" description="Horizontal fork force F_s tan(alpha0) (paper eq. 8)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="distance" valueReference="572" description="Distance travelled" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="road.front" valueReference="573" description="Road height under the front wheel (built-in + external)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="road.rear" valueReference="574" description="Road height under the rear wheel (the front wheel&apos;s road one wheelbase later)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="vehicle.a_x" valueReference="575" description="The vehicle&apos;s own longitudinal acceleration over the last step (from the speed input&apos;s derivative and changes)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="hands.ahw_x" valueReference="580" description="Wh-weighted longitudinal acceleration at the handlebar (ISO 5349-1)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="hands.ahw_z" valueReference="581" description="Wh-weighted vertical acceleration at the handlebar (ISO 5349-1)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="hands.ahw_x_rms" valueReference="582" description="r.m.s. of hands.ahw_x since the start" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="hands.ahw_z_rms" valueReference="583" description="r.m.s. of hands.ahw_z since the start" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="hands.a_hv" valueReference="584" description="Vibration total value sqrt(ahw_x_rms^2 + ahw_z_rms^2) over the modelled axes (x, z)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="exposure.wbv_a8" valueReference="590" description="Whole-body daily exposure A(8) = max(1.4 feet.awx_rms, feet.awz_rms) sqrt(exposure.daily/8 h)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="exposure.wbv_vdv" valueReference="591" description="Whole-body daily VDV = max(1.4 feet.vdv_x, feet.vdv_z) (exposure.daily/T)^(1/4)" causality="output" variability="continuous" initial="calculated" declaredType="m/s1.75"/>
    <Float64 name="exposure.hav_a8" valueReference="592" description="Hand-arm daily exposure A(8) = hands.a_hv sqrt(exposure.daily/8 h)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Int32 name="exposure.wbv_zone" valueReference="593" description="Whole body: 0 below the action value, 1 from action to limit, 2 above the limit value (worse of A(8) and VDV)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="exposure.hav_zone" valueReference="594" description="Hand-arm: 0 below the action value, 1 from action to limit, 2 above the limit value" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="exposure.wbv_time_to_action" valueReference="595" description="Riding time per day that reaches the whole-body action value (1e9 s if never)" causality="output" variability="continuous" initial="calculated" declaredType="s"/>
    <Float64 name="exposure.wbv_time_to_limit" valueReference="596" description="Riding time per day that reaches the whole-body limit value (1e9 s if never)" causality="output" variability="continuous" initial="calculated" declaredType="s"/>
    <Float64 name="exposure.hav_time_to_action" valueReference="597" description="Riding time per day that reaches the hand-arm action value (1e9 s if never)" causality="output" variability="continuous" initial="calculated" declaredType="s"/>
    <Float64 name="exposure.hav_time_to_limit" valueReference="598" description="Riding time per day that reaches the hand-arm limit value (1e9 s if never)" causality="output" variability="continuous" initial="calculated" declaredType="s"/>
    <Float64 name="filter.wk_heave[1]" valueReference="600" description="Wk filter of the body heave acceleration, state 1 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="filter.wk_heave[2]" valueReference="601" description="Wk filter of the body heave acceleration, state 2 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="filter.wk_heave[3]" valueReference="602" description="Wk filter of the body heave acceleration, state 3 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="filter.wk_heave[4]" valueReference="603" description="Wk filter of the body heave acceleration, state 4 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="filter.wk_heave[5]" valueReference="604" description="Wk filter of the body heave acceleration, state 5 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="filter.wk_heave[6]" valueReference="605" description="Wk filter of the body heave acceleration, state 6 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="filter.wk_heave[7]" valueReference="606" description="Wk filter of the body heave acceleration, state 7 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="filter.wk_heave[8]" valueReference="607" description="Wk filter of the body heave acceleration, state 8 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="filter.wk_pitch[1]" valueReference="610" description="Wk filter of the body pitch acceleration, state 1 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="filter.wk_pitch[2]" valueReference="611" description="Wk filter of the body pitch acceleration, state 2 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="filter.wk_pitch[3]" valueReference="612" description="Wk filter of the body pitch acceleration, state 3 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="filter.wk_pitch[4]" valueReference="613" description="Wk filter of the body pitch acceleration, state 4 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="filter.wk_pitch[5]" valueReference="614" description="Wk filter of the body pitch acceleration, state 5 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="filter.wk_pitch[6]" valueReference="615" description="Wk filter of the body pitch acceleration, state 6 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="filter.wk_pitch[7]" valueReference="616" description="Wk filter of the body pitch acceleration, state 7 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="filter.wk_pitch[8]" valueReference="617" description="Wk filter of the body pitch acceleration, state 8 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="filter.wd_pitch[1]" valueReference="620" description="Wd filter of the body pitch acceleration, state 1 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="filter.wd_pitch[2]" valueReference="621" description="Wd filter of the body pitch acceleration, state 2 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="filter.wd_pitch[3]" valueReference="622" description="Wd filter of the body pitch acceleration, state 3 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="filter.wd_pitch[4]" valueReference="623" description="Wd filter of the body pitch acceleration, state 4 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="filter.wd_pitch[5]" valueReference="624" description="Wd filter of the body pitch acceleration, state 5 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="filter.wd_pitch[6]" valueReference="625" description="Wd filter of the body pitch acceleration, state 6 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="feet.awz_int2" valueReference="630" description="Integral of feet.awz^2 since the start (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="m2/s3"/>
    <Float64 name="feet.awx_int2" valueReference="631" description="Integral of feet.awx^2 since the start (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="m2/s3"/>
    <Float64 name="seat.awz_int2" valueReference="632" description="Integral of seat.awz^2 since the start (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="m2/s3"/>
    <Float64 name="seat.awx_int2" valueReference="633" description="Integral of seat.awx^2 since the start (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="m2/s3"/>
    <Float64 name="feet.awz_int4" valueReference="640" description="Integral of feet.awz^4 since the start (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="m4/s7"/>
    <Float64 name="feet.awx_int4" valueReference="641" description="Integral of feet.awx^4 since the start (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="m4/s7"/>
    <Float64 name="seat.awz_int4" valueReference="642" description="Integral of seat.awz^4 since the start (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="m4/s7"/>
    <Float64 name="seat.awx_int4" valueReference="643" description="Integral of seat.awx^4 since the start (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="m4/s7"/>
    <Float64 name="filter.wd_accel[1]" valueReference="660" description="Wd filter of the vehicle acceleration, state 1 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="filter.wd_accel[2]" valueReference="661" description="Wd filter of the vehicle acceleration, state 2 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="filter.wd_accel[3]" valueReference="662" description="Wd filter of the vehicle acceleration, state 3 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="filter.wd_accel[4]" valueReference="663" description="Wd filter of the vehicle acceleration, state 4 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="filter.wd_accel[5]" valueReference="664" description="Wd filter of the vehicle acceleration, state 5 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="filter.wd_accel[6]" valueReference="665" description="Wd filter of the vehicle acceleration, state 6 (a continuous state of Model Exchange)" causality="local" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="tire.front_indicator" valueReference="650" description="Event indicator of the front tyre in Model Exchange: its linear contact force (negative off the road) with tire.liftoff, its static preload without" causality="local" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="tire.rear_indicator" valueReference="651" description="Event indicator of the rear tyre in Model Exchange: its linear contact force (negative off the road) with tire.liftoff, its static preload without" causality="local" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="der(body.z)" valueReference="700" description="Time derivative of body.z" causality="local" variability="continuous" initial="calculated" declaredType="m/s" derivative="560"/>
    <Float64 name="der(body.pitch)" valueReference="701" description="Time derivative of body.pitch" causality="local" variability="continuous" initial="calculated" declaredType="rad/s" derivative="561"/>
    <Float64 name="der(wheel_front.z)" valueReference="702" description="Time derivative of wheel_front.z" causality="local" variability="continuous" initial="calculated" declaredType="m/s" derivative="564"/>
    <Float64 name="der(body.vz)" valueReference="703" description="Time derivative of body.vz" causality="local" variability="continuous" initial="calculated" declaredType="m/s2" derivative="562"/>
    <Float64 name="der(body.pitch_rate)" valueReference="704" description="Time derivative of body.pitch_rate" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="563"/>
    <Float64 name="der(wheel_front.vz)" valueReference="705" description="Time derivative of wheel_front.vz" causality="local" variability="continuous" initial="calculated" declaredType="m/s2" derivative="565"/>
    <Float64 name="der(filter.wk_heave[1])" valueReference="706" description="Time derivative of filter.wk_heave[1]" causality="local" variability="continuous" initial="calculated" declaredType="m/s3" derivative="600"/>
    <Float64 name="der(filter.wk_heave[2])" valueReference="707" description="Time derivative of filter.wk_heave[2]" causality="local" variability="continuous" initial="calculated" declaredType="m/s3" derivative="601"/>
    <Float64 name="der(filter.wk_heave[3])" valueReference="708" description="Time derivative of filter.wk_heave[3]" causality="local" variability="continuous" initial="calculated" declaredType="m/s3" derivative="602"/>
    <Float64 name="der(filter.wk_heave[4])" valueReference="709" description="Time derivative of filter.wk_heave[4]" causality="local" variability="continuous" initial="calculated" declaredType="m/s3" derivative="603"/>
    <Float64 name="der(filter.wk_heave[5])" valueReference="710" description="Time derivative of filter.wk_heave[5]" causality="local" variability="continuous" initial="calculated" declaredType="m/s3" derivative="604"/>
    <Float64 name="der(filter.wk_heave[6])" valueReference="711" description="Time derivative of filter.wk_heave[6]" causality="local" variability="continuous" initial="calculated" declaredType="m/s3" derivative="605"/>
    <Float64 name="der(filter.wk_heave[7])" valueReference="712" description="Time derivative of filter.wk_heave[7]" causality="local" variability="continuous" initial="calculated" declaredType="m/s3" derivative="606"/>
    <Float64 name="der(filter.wk_heave[8])" valueReference="713" description="Time derivative of filter.wk_heave[8]" causality="local" variability="continuous" initial="calculated" declaredType="m/s3" derivative="607"/>
    <Float64 name="der(filter.wk_pitch[1])" valueReference="714" description="Time derivative of filter.wk_pitch[1]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s3" derivative="610"/>
    <Float64 name="der(filter.wk_pitch[2])" valueReference="715" description="Time derivative of filter.wk_pitch[2]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s3" derivative="611"/>
    <Float64 name="der(filter.wk_pitch[3])" valueReference="716" description="Time derivative of filter.wk_pitch[3]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s3" derivative="612"/>
    <Float64 name="der(filter.wk_pitch[4])" valueReference="717" description="Time derivative of filter.wk_pitch[4]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s3" derivative="613"/>
    <Float64 name="der(filter.wk_pitch[5])" valueReference="718" description="Time derivative of filter.wk_pitch[5]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s3" derivative="614"/>
    <Float64 name="der(filter.wk_pitch[6])" valueReference="719" description="Time derivative of filter.wk_pitch[6]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s3" derivative="615"/>
    <Float64 name="der(filter.wk_pitch[7])" valueReference="720" description="Time derivative of filter.wk_pitch[7]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s3" derivative="616"/>
    <Float64 name="der(filter.wk_pitch[8])" valueReference="721" description="Time derivative of filter.wk_pitch[8]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s3" derivative="617"/>
    <Float64 name="der(filter.wd_pitch[1])" valueReference="722" description="Time derivative of filter.wd_pitch[1]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s3" derivative="620"/>
    <Float64 name="der(filter.wd_pitch[2])" valueReference="723" description="Time derivative of filter.wd_pitch[2]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s3" derivative="621"/>
    <Float64 name="der(filter.wd_pitch[3])" valueReference="724" description="Time derivative of filter.wd_pitch[3]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s3" derivative="622"/>
    <Float64 name="der(filter.wd_pitch[4])" valueReference="725" description="Time derivative of filter.wd_pitch[4]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s3" derivative="623"/>
    <Float64 name="der(filter.wd_pitch[5])" valueReference="726" description="Time derivative of filter.wd_pitch[5]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s3" derivative="624"/>
    <Float64 name="der(filter.wd_pitch[6])" valueReference="727" description="Time derivative of filter.wd_pitch[6]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s3" derivative="625"/>
    <Float64 name="der(feet.awz_int2)" valueReference="728" description="Time derivative of feet.awz_int2" causality="local" variability="continuous" initial="calculated" declaredType="m2/s4" derivative="630"/>
    <Float64 name="der(feet.awx_int2)" valueReference="729" description="Time derivative of feet.awx_int2" causality="local" variability="continuous" initial="calculated" declaredType="m2/s4" derivative="631"/>
    <Float64 name="der(seat.awz_int2)" valueReference="730" description="Time derivative of seat.awz_int2" causality="local" variability="continuous" initial="calculated" declaredType="m2/s4" derivative="632"/>
    <Float64 name="der(seat.awx_int2)" valueReference="731" description="Time derivative of seat.awx_int2" causality="local" variability="continuous" initial="calculated" declaredType="m2/s4" derivative="633"/>
    <Float64 name="der(feet.awz_int4)" valueReference="732" description="Time derivative of feet.awz_int4" causality="local" variability="continuous" initial="calculated" declaredType="m4/s8" derivative="640"/>
    <Float64 name="der(feet.awx_int4)" valueReference="733" description="Time derivative of feet.awx_int4" causality="local" variability="continuous" initial="calculated" declaredType="m4/s8" derivative="641"/>
    <Float64 name="der(seat.awz_int4)" valueReference="734" description="Time derivative of seat.awz_int4" causality="local" variability="continuous" initial="calculated" declaredType="m4/s8" derivative="642"/>
    <Float64 name="der(seat.awx_int4)" valueReference="735" description="Time derivative of seat.awx_int4" causality="local" variability="continuous" initial="calculated" declaredType="m4/s8" derivative="643"/>
    <Float64 name="der(distance)" valueReference="736" description="Time derivative of distance" causality="local" variability="continuous" initial="calculated" declaredType="m/s" derivative="572"/>
    <Float64 name="der(filter.wd_accel[1])" valueReference="737" description="Time derivative of filter.wd_accel[1]" causality="local" variability="continuous" initial="calculated" declaredType="m/s3" derivative="660"/>
    <Float64 name="der(filter.wd_accel[2])" valueReference="738" description="Time derivative of filter.wd_accel[2]" causality="local" variability="continuous" initial="calculated" declaredType="m/s3" derivative="661"/>
    <Float64 name="der(filter.wd_accel[3])" valueReference="739" description="Time derivative of filter.wd_accel[3]" causality="local" variability="continuous" initial="calculated" declaredType="m/s3" derivative="662"/>
    <Float64 name="der(filter.wd_accel[4])" valueReference="740" description="Time derivative of filter.wd_accel[4]" causality="local" variability="continuous" initial="calculated" declaredType="m/s3" derivative="663"/>
    <Float64 name="der(filter.wd_accel[5])" valueReference="741" description="Time derivative of filter.wd_accel[5]" causality="local" variability="continuous" initial="calculated" declaredType="m/s3" derivative="664"/>
    <Float64 name="der(filter.wd_accel[6])" valueReference="742" description="Time derivative of filter.wd_accel[6]" causality="local" variability="continuous" initial="calculated" declaredType="m/s3" derivative="665"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="500" dependencies="2 560 561 564 562 563 565 572"/>
    <Output valueReference="501" dependencies="2 560 561 564 562 563 565 572"/>
    <Output valueReference="502" dependencies="2 560 561 564 562 563 565 572"/>
    <Output valueReference="503" dependencies="2 560 561 564 562 563 565 572"/>
    <Output valueReference="504" dependencies="2 560 561 564 562 563 565 572"/>
    <Output valueReference="505" dependencies="2 560 561 564 562 563 565 572"/>
    <Output valueReference="510" dependencies="600 601 602 603 604 605 606 607 610 611 612 613 614 615 616 617 620 621 622 623 624 625 630 631 632 633 640 641 642 643 660 661 662 663 664 665"/>
    <Output valueReference="511" dependencies="600 601 602 603 604 605 606 607 610 611 612 613 614 615 616 617 620 621 622 623 624 625 630 631 632 633 640 641 642 643 660 661 662 663 664 665"/>
    <Output valueReference="512" dependencies="600 601 602 603 604 605 606 607 610 611 612 613 614 615 616 617 620 621 622 623 624 625 630 631 632 633 640 641 642 643 660 661 662 663 664 665"/>
    <Output valueReference="513" dependencies="600 601 602 603 604 605 606 607 610 611 612 613 614 615 616 617 620 621 622 623 624 625 630 631 632 633 640 641 642 643 660 661 662 663 664 665"/>
    <Output valueReference="514" dependencies="600 601 602 603 604 605 606 607 610 611 612 613 614 615 616 617 620 621 622 623 624 625 630 631 632 633 640 641 642 643 660 661 662 663 664 665"/>
    <Output valueReference="515" dependencies="600 601 602 603 604 605 606 607 610 611 612 613 614 615 616 617 620 621 622 623 624 625 630 631 632 633 640 641 642 643 660 661 662 663 664 665"/>
    <Output valueReference="516" dependencies="600 601 602 603 604 605 606 607 610 611 612 613 614 615 616 617 620 621 622 623 624 625 630 631 632 633 640 641 642 643 660 661 662 663 664 665"/>
    <Output valueReference="517" dependencies="600 601 602 603 604 605 606 607 610 611 612 613 614 615 616 617 620 621 622 623 624 625 630 631 632 633 640 641 642 643 660 661 662 663 664 665"/>
    <Output valueReference="518" dependencies="600 601 602 603 604 605 606 607 610 611 612 613 614 615 616 617 620 621 622 623 624 625 630 631 632 633 640 641 642 643 660 661 662 663 664 665"/>
    <Output valueReference="519" dependencies="600 601 602 603 604 605 606 607 610 611 612 613 614 615 616 617 620 621 622 623 624 625 630 631 632 633 640 641 642 643 660 661 662 663 664 665"/>
    <Output valueReference="520" dependencies="600 601 602 603 604 605 606 607 610 611 612 613 614 615 616 617 620 621 622 623 624 625 630 631 632 633 640 641 642 643 660 661 662 663 664 665"/>
    <Output valueReference="530" dependencies="600 601 602 603 604 605 606 607 610 611 612 613 614 615 616 617 620 621 622 623 624 625 630 631 632 633 640 641 642 643 660 661 662 663 664 665"/>
    <Output valueReference="531" dependencies="600 601 602 603 604 605 606 607 610 611 612 613 614 615 616 617 620 621 622 623 624 625 630 631 632 633 640 641 642 643 660 661 662 663 664 665"/>
    <Output valueReference="532" dependencies="600 601 602 603 604 605 606 607 610 611 612 613 614 615 616 617 620 621 622 623 624 625 630 631 632 633 640 641 642 643 660 661 662 663 664 665"/>
    <Output valueReference="533" dependencies="600 601 602 603 604 605 606 607 610 611 612 613 614 615 616 617 620 621 622 623 624 625 630 631 632 633 640 641 642 643 660 661 662 663 664 665"/>
    <Output valueReference="534" dependencies="600 601 602 603 604 605 606 607 610 611 612 613 614 615 616 617 620 621 622 623 624 625 630 631 632 633 640 641 642 643 660 661 662 663 664 665"/>
    <Output valueReference="535" dependencies="600 601 602 603 604 605 606 607 610 611 612 613 614 615 616 617 620 621 622 623 624 625 630 631 632 633 640 641 642 643 660 661 662 663 664 665"/>
    <Output valueReference="536" dependencies="600 601 602 603 604 605 606 607 610 611 612 613 614 615 616 617 620 621 622 623 624 625 630 631 632 633 640 641 642 643 660 661 662 663 664 665"/>
    <Output valueReference="537" dependencies="600 601 602 603 604 605 606 607 610 611 612 613 614 615 616 617 620 621 622 623 624 625 630 631 632 633 640 641 642 643 660 661 662 663 664 665"/>
    <Output valueReference="538" dependencies="600 601 602 603 604 605 606 607 610 611 612 613 614 615 616 617 620 621 622 623 624 625 630 631 632 633 640 641 642 643 660 661 662 663 664 665"/>
    <Output valueReference="539" dependencies="600 601 602 603 604 605 606 607 610 611 612 613 614 615 616 617 620 621 622 623 624 625 630 631 632 633 640 641 642 643 660 661 662 663 664 665"/>
    <Output valueReference="540" dependencies="600 601 602 603 604 605 606 607 610 611 612 613 614 615 616 617 620 621 622 623 624 625 630 631 632 633 640 641 642 643 660 661 662 663 664 665"/>
    <Output valueReference="550" dependencies="600 601 602 603 604 605 606 607 610 611 612 613 614 615 616 617 620 621 622 623 624 625 630 631 632 633 640 641 642 643 660 661 662 663 664 665"/>
    <Output valueReference="551" dependencies="600 601 602 603 604 605 606 607 610 611 612 613 614 615 616 617 620 621 622 623 624 625 630 631 632 633 640 641 642 643 660 661 662 663 664 665"/>
    <Output valueReference="552" dependencies="600 601 602 603 604 605 606 607 610 611 612 613 614 615 616 617 620 621 622 623 624 625 630 631 632 633 640 641 642 643 660 661 662 663 664 665"/>
    <Output valueReference="553" dependencies="600 601 602 603 604 605 606 607 610 611 612 613 614 615 616 617 620 621 622 623 624 625 630 631 632 633 640 641 642 643 660 661 662 663 664 665"/>
    <Output valueReference="554" dependencies="600 601 602 603 604 605 606 607 610 611 612 613 614 615 616 617 620 621 622 623 624 625 630 631 632 633 640 641 642 643 660 661 662 663 664 665"/>
    <Output valueReference="555" dependencies="600 601 602 603 604 605 606 607 610 611 612 613 614 615 616 617 620 621 622 623 624 625 630 631 632 633 640 641 642 643 660 661 662 663 664 665"/>
    <Output valueReference="560" dependencies="560 561 564 562 563 565 572"/>
    <Output valueReference="561" dependencies="560 561 564 562 563 565 572"/>
    <Output valueReference="562" dependencies="560 561 564 562 563 565 572"/>
    <Output valueReference="563" dependencies="560 561 564 562 563 565 572"/>
    <Output valueReference="564" dependencies="560 561 564 562 563 565 572"/>
    <Output valueReference="565" dependencies="560 561 564 562 563 565 572"/>
    <Output valueReference="566" dependencies="1 2 560 561 564 562 563 565 572"/>
    <Output valueReference="567" dependencies="2 560 561 564 562 563 565 572"/>
    <Output valueReference="568" dependencies="1 2 560 561 564 562 563 565 572"/>
    <Output valueReference="569" dependencies="2 560 561 564 562 563 565 572"/>
    <Output valueReference="570" dependencies="560 561 564 562 563 565 572"/>
    <Output valueReference="571" dependencies="560 561 564 562 563 565 572"/>
    <Output valueReference="572" dependencies="572"/>
    <Output valueReference="573" dependencies="1 560 561 564 562 563 565 572"/>
    <Output valueReference="574" dependencies="560 561 564 562 563 565 572"/>
    <Output valueReference="575" dependencies="560 561 564 562 563 565 572"/>
    <Output valueReference="580" dependencies=""/>
    <Output valueReference="581" dependencies=""/>
    <Output valueReference="582" dependencies=""/>
    <Output valueReference="583" dependencies=""/>
    <Output valueReference="584" dependencies=""/>
    <Output valueReference="590" dependencies=""/>
    <Output valueReference="591" dependencies=""/>
    <Output valueReference="592" dependencies=""/>
    <Output valueReference="593" dependencies=""/>
    <Output valueReference="594" dependencies=""/>
    <Output valueReference="595" dependencies=""/>
    <Output valueReference="596" dependencies=""/>
    <Output valueReference="597" dependencies=""/>
    <Output valueReference="598" dependencies=""/>
    <ContinuousStateDerivative valueReference="700"/>
    <ContinuousStateDerivative valueReference="701"/>
    <ContinuousStateDerivative valueReference="702"/>
    <ContinuousStateDerivative valueReference="703"/>
    <ContinuousStateDerivative valueReference="704"/>
    <ContinuousStateDerivative valueReference="705"/>
    <ContinuousStateDerivative valueReference="706"/>
    <ContinuousStateDerivative valueReference="707"/>
    <ContinuousStateDerivative valueReference="708"/>
    <ContinuousStateDerivative valueReference="709"/>
    <ContinuousStateDerivative valueReference="710"/>
    <ContinuousStateDerivative valueReference="711"/>
    <ContinuousStateDerivative valueReference="712"/>
    <ContinuousStateDerivative valueReference="713"/>
    <ContinuousStateDerivative valueReference="714"/>
    <ContinuousStateDerivative valueReference="715"/>
    <ContinuousStateDerivative valueReference="716"/>
    <ContinuousStateDerivative valueReference="717"/>
    <ContinuousStateDerivative valueReference="718"/>
    <ContinuousStateDerivative valueReference="719"/>
    <ContinuousStateDerivative valueReference="720"/>
    <ContinuousStateDerivative valueReference="721"/>
    <ContinuousStateDerivative valueReference="722"/>
    <ContinuousStateDerivative valueReference="723"/>
    <ContinuousStateDerivative valueReference="724"/>
    <ContinuousStateDerivative valueReference="725"/>
    <ContinuousStateDerivative valueReference="726"/>
    <ContinuousStateDerivative valueReference="727"/>
    <ContinuousStateDerivative valueReference="728"/>
    <ContinuousStateDerivative valueReference="729"/>
    <ContinuousStateDerivative valueReference="730"/>
    <ContinuousStateDerivative valueReference="731"/>
    <ContinuousStateDerivative valueReference="732"/>
    <ContinuousStateDerivative valueReference="733"/>
    <ContinuousStateDerivative valueReference="734"/>
    <ContinuousStateDerivative valueReference="735"/>
    <ContinuousStateDerivative valueReference="736"/>
    <ContinuousStateDerivative valueReference="737"/>
    <ContinuousStateDerivative valueReference="738"/>
    <ContinuousStateDerivative valueReference="739"/>
    <ContinuousStateDerivative valueReference="740"/>
    <ContinuousStateDerivative valueReference="741"/>
    <ContinuousStateDerivative valueReference="742"/>
    <InitialUnknown valueReference="300"/>
    <InitialUnknown valueReference="301"/>
    <InitialUnknown valueReference="500"/>
    <InitialUnknown valueReference="501"/>
    <InitialUnknown valueReference="502"/>
    <InitialUnknown valueReference="503"/>
    <InitialUnknown valueReference="504"/>
    <InitialUnknown valueReference="505"/>
    <InitialUnknown valueReference="510"/>
    <InitialUnknown valueReference="511"/>
    <InitialUnknown valueReference="512"/>
    <InitialUnknown valueReference="513"/>
    <InitialUnknown valueReference="514"/>
    <InitialUnknown valueReference="515"/>
    <InitialUnknown valueReference="516"/>
    <InitialUnknown valueReference="517"/>
    <InitialUnknown valueReference="518"/>
    <InitialUnknown valueReference="519"/>
    <InitialUnknown valueReference="520"/>
    <InitialUnknown valueReference="530"/>
    <InitialUnknown valueReference="531"/>
    <InitialUnknown valueReference="532"/>
    <InitialUnknown valueReference="533"/>
    <InitialUnknown valueReference="534"/>
    <InitialUnknown valueReference="535"/>
    <InitialUnknown valueReference="536"/>
    <InitialUnknown valueReference="537"/>
    <InitialUnknown valueReference="538"/>
    <InitialUnknown valueReference="539"/>
    <InitialUnknown valueReference="540"/>
    <InitialUnknown valueReference="550"/>
    <InitialUnknown valueReference="551"/>
    <InitialUnknown valueReference="552"/>
    <InitialUnknown valueReference="553"/>
    <InitialUnknown valueReference="554"/>
    <InitialUnknown valueReference="555"/>
    <InitialUnknown valueReference="560"/>
    <InitialUnknown valueReference="561"/>
    <InitialUnknown valueReference="562"/>
    <InitialUnknown valueReference="563"/>
    <InitialUnknown valueReference="564"/>
    <InitialUnknown valueReference="565"/>
    <InitialUnknown valueReference="566"/>
    <InitialUnknown valueReference="567"/>
    <InitialUnknown valueReference="568"/>
    <InitialUnknown valueReference="569"/>
    <InitialUnknown valueReference="570"/>
    <InitialUnknown valueReference="571"/>
    <InitialUnknown valueReference="572"/>
    <InitialUnknown valueReference="573"/>
    <InitialUnknown valueReference="574"/>
    <InitialUnknown valueReference="575"/>
    <InitialUnknown valueReference="580"/>
    <InitialUnknown valueReference="581"/>
    <InitialUnknown valueReference="582"/>
    <InitialUnknown valueReference="583"/>
    <InitialUnknown valueReference="584"/>
    <InitialUnknown valueReference="590"/>
    <InitialUnknown valueReference="591"/>
    <InitialUnknown valueReference="592"/>
    <InitialUnknown valueReference="593"/>
    <InitialUnknown valueReference="594"/>
    <InitialUnknown valueReference="595"/>
    <InitialUnknown valueReference="596"/>
    <InitialUnknown valueReference="597"/>
    <InitialUnknown valueReference="598"/>
    <InitialUnknown valueReference="600"/>
    <InitialUnknown valueReference="601"/>
    <InitialUnknown valueReference="602"/>
    <InitialUnknown valueReference="603"/>
    <InitialUnknown valueReference="604"/>
    <InitialUnknown valueReference="605"/>
    <InitialUnknown valueReference="606"/>
    <InitialUnknown valueReference="607"/>
    <InitialUnknown valueReference="610"/>
    <InitialUnknown valueReference="611"/>
    <InitialUnknown valueReference="612"/>
    <InitialUnknown valueReference="613"/>
    <InitialUnknown valueReference="614"/>
    <InitialUnknown valueReference="615"/>
    <InitialUnknown valueReference="616"/>
    <InitialUnknown valueReference="617"/>
    <InitialUnknown valueReference="620"/>
    <InitialUnknown valueReference="621"/>
    <InitialUnknown valueReference="622"/>
    <InitialUnknown valueReference="623"/>
    <InitialUnknown valueReference="624"/>
    <InitialUnknown valueReference="625"/>
    <InitialUnknown valueReference="630"/>
    <InitialUnknown valueReference="631"/>
    <InitialUnknown valueReference="632"/>
    <InitialUnknown valueReference="633"/>
    <InitialUnknown valueReference="640"/>
    <InitialUnknown valueReference="641"/>
    <InitialUnknown valueReference="642"/>
    <InitialUnknown valueReference="643"/>
    <InitialUnknown valueReference="660"/>
    <InitialUnknown valueReference="661"/>
    <InitialUnknown valueReference="662"/>
    <InitialUnknown valueReference="663"/>
    <InitialUnknown valueReference="664"/>
    <InitialUnknown valueReference="665"/>
    <InitialUnknown valueReference="700"/>
    <InitialUnknown valueReference="701"/>
    <InitialUnknown valueReference="702"/>
    <InitialUnknown valueReference="703"/>
    <InitialUnknown valueReference="704"/>
    <InitialUnknown valueReference="705"/>
    <InitialUnknown valueReference="706"/>
    <InitialUnknown valueReference="707"/>
    <InitialUnknown valueReference="708"/>
    <InitialUnknown valueReference="709"/>
    <InitialUnknown valueReference="710"/>
    <InitialUnknown valueReference="711"/>
    <InitialUnknown valueReference="712"/>
    <InitialUnknown valueReference="713"/>
    <InitialUnknown valueReference="714"/>
    <InitialUnknown valueReference="715"/>
    <InitialUnknown valueReference="716"/>
    <InitialUnknown valueReference="717"/>
    <InitialUnknown valueReference="718"/>
    <InitialUnknown valueReference="719"/>
    <InitialUnknown valueReference="720"/>
    <InitialUnknown valueReference="721"/>
    <InitialUnknown valueReference="722"/>
    <InitialUnknown valueReference="723"/>
    <InitialUnknown valueReference="724"/>
    <InitialUnknown valueReference="725"/>
    <InitialUnknown valueReference="726"/>
    <InitialUnknown valueReference="727"/>
    <InitialUnknown valueReference="728"/>
    <InitialUnknown valueReference="729"/>
    <InitialUnknown valueReference="730"/>
    <InitialUnknown valueReference="731"/>
    <InitialUnknown valueReference="732"/>
    <InitialUnknown valueReference="733"/>
    <InitialUnknown valueReference="734"/>
    <InitialUnknown valueReference="735"/>
    <InitialUnknown valueReference="736"/>
    <InitialUnknown valueReference="737"/>
    <InitialUnknown valueReference="738"/>
    <InitialUnknown valueReference="739"/>
    <InitialUnknown valueReference="740"/>
    <InitialUnknown valueReference="741"/>
    <InitialUnknown valueReference="742"/>
    <EventIndicator valueReference="650"/>
    <EventIndicator valueReference="651"/>
  </ModelStructure>
</fmiModelDescription>
