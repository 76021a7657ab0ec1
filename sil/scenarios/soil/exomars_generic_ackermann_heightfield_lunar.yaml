# Issue 16: the ExoMars generic Ackermann on the undulating height field of
# sil/scenarios/exomars_generic_ackermann_heightfield.yaml, the ground being the
# lunar soil set of sil/rovers/soils.yaml instead of rigid: soil on a height field.
name: ExoMars generic Ackermann, height field of lunar soil
rover: exomars
seed: 1
duration_s: 60
terrain:
  kind: heightfield
  file: ../terrain/exomars_undulating.pgm
  cell_m: 0.2
  height_scale_m: 0.0005
  origin_x_m: -6.0
  origin_y_m: -8.5
  soil: lunar_soil
commands:
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: generic-ackermann, icr_x_m: -0.3, icr_y_m: -2.5, speed_mps: 0.04}
