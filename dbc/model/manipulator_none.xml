<!-- GENERATED: heavylift deck manipulator, payload variant 'none'.
     Three complete files (heavy/light/none) because pinocchio's MJCF parser does
     not support <include>; only the payload body and the slot fixture differ.
     Numbers and reasoning: README.md beside this file. -->
<mujoco model="manipulator_none">
  <compiler angle="radian" autolimits="true"/>
  <!-- 1 ms = the controller period; implicitfast integrates joint damping implicitly -->
  <option timestep="0.001" integrator="implicitfast" cone="pyramidal" gravity="0 0 -9.81"/>
  <size memory="4M"/>

  <custom>
    <!-- transmission numbers shared by plant, drive firmware and controller.
         F_nut = tau_motor * 2*pi*R_g / L ; reflected_mass = (J_m R_g^2 + J_s)(2 pi/L)^2 -->
    <numeric name="la_a_lead" data="0.02"/>
    <numeric name="la_a_gear_ratio" data="5"/>
    <numeric name="la_a_rotor_inertia" data="0.004"/>
    <numeric name="la_a_screw_inertia" data="0.01"/>
    <numeric name="la_a_max_force" data="150000"/>
    <numeric name="la_a_reflected_mass" data="10856.6"/>
    <!-- what each actuator drive has stored for its screw friction feed-forward
         (drives/screw_friction.py): c0 [N], c1 [N/N], cv [N s/m] as the drive itself learned
         them from zero in 60 s of the light Patrol (gateway.sim.runner, seed 1); the breakaway
         ratio from the commissioning breakaway test (tests/plant/test_friction.py) -->
    <numeric name="la_a_screw_coulomb" data="1508"/>
    <numeric name="la_a_screw_load_slope" data="0.0045"/>
    <numeric name="la_a_screw_viscous" data="13803"/>
    <numeric name="la_a_screw_breakaway_ratio" data="1.43"/>
    <numeric name="la_b_lead" data="0.02"/>
    <numeric name="la_b_gear_ratio" data="5"/>
    <numeric name="la_b_rotor_inertia" data="0.004"/>
    <numeric name="la_b_screw_inertia" data="0.01"/>
    <numeric name="la_b_max_force" data="150000"/>
    <numeric name="la_b_reflected_mass" data="10856.6"/>
    <numeric name="la_b_screw_coulomb" data="1661"/>
    <numeric name="la_b_screw_load_slope" data="0.0013"/>
    <numeric name="la_b_screw_viscous" data="5099"/>
    <numeric name="la_b_screw_breakaway_ratio" data="1.43"/>
    <numeric name="la_j3_lead" data="0.01"/>
    <numeric name="la_j3_gear_ratio" data="3"/>
    <numeric name="la_j3_rotor_inertia" data="0.001"/>
    <numeric name="la_j3_screw_inertia" data="0.002"/>
    <numeric name="la_j3_max_force" data="40000"/>
    <numeric name="la_j3_reflected_mass" data="4342.63"/>
    <numeric name="la_j3_screw_coulomb" data="476"/>
    <numeric name="la_j3_screw_load_slope" data="0.0001"/>
    <numeric name="la_j3_screw_viscous" data="4245"/>
    <numeric name="la_j3_screw_breakaway_ratio" data="1.43"/>
    <numeric name="dd_j4_max_torque" data="30000"/>
    <numeric name="dd_j4_rotor_inertia" data="5"/>
    <numeric name="dd_j5_max_torque" data="8000"/>
    <numeric name="dd_j5_rotor_inertia" data="3"/>
    <numeric name="dd_j6_max_torque" data="8000"/>
    <numeric name="dd_j6_rotor_inertia" data="2"/>
    <numeric name="payload_mass" data="0.001"/>
    <numeric name="slot_clearance" data="0.002"/>
    <numeric name="nominal_q" data="0 0 0.3 0 0 0"/>
  </custom>

  <default>
    <!-- stiff frictionloss rows (time constant 2 dt, impedance ~1): real stiction with
         creep below ~1e-5 rad/s at 10 % of the level, instead of MuJoCo's soft default -->
    <joint solreffriction="0.002 1" solimpfriction="0.9999 0.9999 0.001"/>
    <tendon solreffriction="0.002 1" solimpfriction="0.9999 0.9999 0.001"/>
    <geom contype="0" conaffinity="0"/>
    <default class="visual"><geom contype="0" conaffinity="0" density="0" group="1"/></default>
    <!-- payload collides only with world fixtures (conaffinity=1 there) -->
    <default class="payload"><geom contype="1" conaffinity="0" density="0" condim="3" friction="0.3 0.005 0.0001"
        solref="0.004 1" solimp="0.95 0.99 0.001 0.5 2" rgba="0.2 0.5 0.9 1"/></default>
    <default class="fixture"><geom contype="0" conaffinity="1" condim="3" friction="0.3 0.005 0.0001"
        solref="0.004 1" solimp="0.95 0.99 0.001 0.5 2" rgba="0.5 0.5 0.5 1"/></default>
  </default>

  <worldbody>
    <geom name="deck" type="plane" size="20 20 0.1" conaffinity="1" rgba="0.3 0.35 0.3 1" solref="0.004 1"/>
    <geom name="slot_left" type="box" pos="5.35 0.216 1.5" size="0.4 0.04 0.231" class="fixture"/>
    <geom name="slot_right" type="box" pos="5.35 -0.216 1.5" size="0.4 0.04 0.231" class="fixture"/>
    <geom name="slot_floor" type="box" pos="5.35 0 1.309" size="0.4 0.176 0.04" class="fixture"/>
    <geom name="slot_ceiling" type="box" pos="5.35 0 1.691" size="0.4 0.176 0.04" class="fixture"/>
    <geom name="slot_back" type="box" pos="5.79 0 1.5" size="0.04 0.256 0.231" class="fixture"/>
    <geom name="slot_stand" type="box" pos="5.35 0 0.6345" size="0.4 0.176 0.6345" class="visual" rgba="0.4 0.4 0.4 1"/>

    <body name="base" pos="0 0 0">
      <inertial pos="0 0 0.4" mass="8000" diaginertia="4266.67 6426.67 9840"/>
      <geom name="base_chassis" type="box" pos="0 0 0.4" size="1.5 1.2 0.4" rgba="0.3 0.3 0.3 1" class="visual"/>
      <site name="imu_site" pos="0 0 0.6" size="0.03"/>
      <site name="la_a_base" pos="0.9 0.85 0.3" size="0.04"/>
      <site name="la_b_base" pos="0.9 -0.85 0.3" size="0.04"/>

      <body name="turret" pos="0 0 0.8">
        <joint name="j1_yaw" type="hinge" axis="0 0 1" range="-0.5 0.5" armature="0"/>
        <inertial pos="0 0 0.3" mass="1500" diaginertia="225 225 360"/>
        <geom name="turret_geom" type="box" pos="0 0 0.3" size="0.6 0.6 0.3" rgba="0.7 0.7 0.2 1" class="visual"/>

        <body name="boom_root" pos="0 0 0.7">
          <!-- axis -y: positive j2 raises the boom -->
          <joint name="j2_pitch" type="hinge" axis="0 -1 0" range="-0.3 0.9" armature="0"/>
          <inertial pos="0.5 0 -0.1" mass="600" diaginertia="30.5 62.5 68"/>
          <geom name="boom_root_geom" type="box" pos="0.5 0 -0.1" size="0.5 0.3 0.25" rgba="0.8 0.6 0.1 1" class="visual"/>
          <site name="la_a_boom" pos="0.9 0.35 -0.4" size="0.04"/>
          <site name="la_b_boom" pos="0.9 -0.35 -0.4" size="0.04"/>

          <body name="boom" pos="1.0 0 0">
            <!-- lumped boom vertical bending; springref = loaded static shape at nominal pose (camber) -->
            <joint name="flex_boom" type="hinge" axis="0 -1 0" stiffness="2.8e+07" springref="0.00108155" damping="53448"/>
            <inertial pos="1.1 0 0" mass="1000" diaginertia="37.7083 420.208 424.167"/>
            <geom name="boom_geom" type="box" pos="1.1 0 0" size="1.1 0.25 0.225" rgba="0.8 0.6 0.1 1" class="visual"/>

            <body name="inner_boom" pos="0.8 0 0">
              <!-- prismatic extension; armature = reflected motor + screw mass of la_j3 -->
              <joint name="j3_extend" type="slide" axis="1 0 0" range="0 1.0" armature="4342.63"/>
              <inertial pos="0.75 0 0" mass="400" diaginertia="7.73333 136.747 137.653"/>
              <geom name="inner_boom_geom" type="box" pos="0.75 0 0" size="1 0.18 0.16" rgba="0.9 0.7 0.2 1" class="visual"/>

              <body name="wrist_pitch" pos="1.7 0 0">
                <joint name="j4_pitch" type="hinge" axis="0 -1 0" range="-1.2 1.2" armature="5"/>
                <inertial pos="0.1 0 0" mass="160" diaginertia="6.66667 4.53333 4.53333"/>
                <geom name="wrist_pitch_geom" type="box" pos="0.1 0 0" size="0.15 0.25 0.25" rgba="0.6 0.6 0.6 1" class="visual"/>

                <body name="wrist_yaw" pos="0.2 0 0">
                  <joint name="j5_yaw" type="hinge" axis="0 0 1" range="-1.5 1.5" armature="3"/>
                  <inertial pos="0.1 0 0" mass="110" diaginertia="2.93333 2.29167 2.29167"/>
                  <geom name="wrist_yaw_geom" type="box" pos="0.1 0 0" size="0.15 0.2 0.2" rgba="0.5 0.5 0.5 1" class="visual"/>

                  <body name="tool" pos="0.2 0 0">
                    <joint name="j6_roll" type="hinge" axis="1 0 0" range="-1.0 1.0" armature="2"/>
                    <inertial pos="0.2 0 -0.09" mass="130" diaginertia="6.396 4.22933 5.63333"/>
                    <geom name="fork_carriage" type="box" pos="0.075 0 0" size="0.075 0.3 0.2" rgba="0.2 0.2 0.2 1" class="visual"/>
                    <geom name="tine_left" type="box" pos="0.4 0.0875 -0.18" size="0.25 0.05 0.025" rgba="0.2 0.2 0.2 1" class="visual"/>
                    <geom name="tine_right" type="box" pos="0.4 -0.0875 -0.18" size="0.25 0.05 0.025" rgba="0.2 0.2 0.2 1" class="visual"/>
                    <site name="handle_site" pos="0.075 0.4 0.15" size="0.03"/>

                    <body name="payload" pos="0.4 0 0">
                      <inertial pos="0 0 0" mass="0.001" diaginertia="1.77083e-05 2.83333e-05 3.10417e-05"/>
                      
                      <site name="payload_site" pos="0 0 0" size="0.03"/>
                      <site name="ft_site" pos="-0.25 0 0" size="0.03"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <tendon>
    <!-- base linear actuators: length and moment arms on j1 AND j2; armature = reflected motor+screw mass -->
    <spatial name="la_a" armature="10856.6" width="0.05"><site site="la_a_base"/><site site="la_a_boom"/></spatial>
    <spatial name="la_b" armature="10856.6" width="0.05"><site site="la_b_base"/><site site="la_b_boom"/></spatial>
  </tendon>

  <actuator>
    <!-- ideal force sources; the Plant converts motor torque to force and clips -->
    <motor name="la_a" tendon="la_a" gear="1"/>
    <motor name="la_b" tendon="la_b" gear="1"/>
    <motor name="la_j3" joint="j3_extend" gear="1"/>
    <motor name="dd_j4" joint="j4_pitch" gear="1"/>
    <motor name="dd_j5" joint="j5_yaw" gear="1"/>
    <motor name="dd_j6" joint="j6_roll" gear="1"/>
  </actuator>

  <sensor>
    <!-- interface load fork -> payload subtree (incl. payload contacts), in ft_site frame -->
    <force name="ft_force" site="ft_site"/>
    <torque name="ft_torque" site="ft_site"/>
    <accelerometer name="imu_acc" site="imu_site"/>
  </sensor>
</mujoco>
