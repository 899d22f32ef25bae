<!-- ndrl: three-link Swimmer in a viscous medium (envs-and-cartpole.md §1.6.1).
     Authored from the spec's facts. Segments are capsules of radius 0.1 and length 1 with
     density 1000, so MuJoCo derives a mass of 35.6047 for each. No geom takes part in
     contacts: the swimmer only feels the medium (inertia-box fluid model). -->
<mujoco model="ndrl_swimmer">
  <compiler angle="degree" inertiafromgeom="true"/>
  <option timestep="0.01" integrator="RK4" density="4000" viscosity="0.1" gravity="0 0 -9.81"/>

  <default>
    <joint armature="0.1"/>
    <geom contype="0" conaffinity="0" condim="1" density="1000"/>
  </default>

  <worldbody>
    <geom name="floor" type="plane" pos="0 0 -0.1" size="40 40 0.1" condim="3"
          contype="0" conaffinity="0"/>
    <body name="torso" pos="0 0 0">
      <joint name="slider1" type="slide" axis="1 0 0" pos="0 0 0" limited="false"/>
      <joint name="slider2" type="slide" axis="0 1 0" pos="0 0 0" limited="false"/>
      <joint name="free_body_rot" type="hinge" axis="0 0 1" pos="0 0 0" limited="false"/>
      <geom name="front" type="capsule" fromto="1.5 0 0 0.5 0 0" size="0.1"/>
      <body name="mid" pos="0.5 0 0">
        <joint name="motor1_rot" type="hinge" axis="0 0 1" pos="0 0 0" limited="true"
               range="-100 100"/>
        <geom name="mid" type="capsule" fromto="0 0 0 -1 0 0" size="0.1"/>
        <body name="back" pos="-1 0 0">
          <joint name="motor2_rot" type="hinge" axis="0 0 1" pos="0 0 0" limited="true"
                 range="-100 100"/>
          <geom name="back" type="capsule" fromto="0 0 0 -1 0 0" size="0.1"/>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="motor1" joint="motor1_rot" gear="150" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="motor2" joint="motor2_rot" gear="150" ctrllimited="true" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
