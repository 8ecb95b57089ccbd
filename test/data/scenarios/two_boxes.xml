<mujoco>
  <asset>
    <material name="box_mat" rgba="0.6 0.5 0.4 1"/>
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="20 20 0.1" user="0.1"/>
    <geom name="box_a" type="box" pos="5 0 1" size="0.5 0.5 1" material="box_mat" user="1.0"/>
    <geom name="box_b" type="box" pos="0 5 1" size="0.5 0.5 1" material="box_mat" user="0.5"/>
    <light name="scene_light_0" directional="true" pos="0 0 20" dir="0 0 -1"/>
  </worldbody>
</mujoco>
