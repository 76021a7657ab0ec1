# The single-wheel test bed (issue 16, build item 4): one ExoMars wheel
# (sil/rovers/exomars.yaml: r 0.1425 m, b 0.12 m, its drive actuator) on a
# carriage carrying a sixth of the rover's Mars weight, turned by the plant's
# DC motor + gearbox model whose current comes from the ADE firmware's drive
# axis (ADE-L DRV front), commanded to 0.5 rad/s (7 cm/s, inside the rover's
# 0.10 m/s) over the flight bus by the OBC emulator. The carriage holds
# each slip against the wheel's rate. Passes when the steady DP, T and
# sinkage are the quasi-static model's within 3 % (DP: of the load) at
# every slip.
name: Soil bed, ExoMars wheel on lunar soil
description: single-wheel test bed, ADE drive axis in the loop, lunar soil (sil/rovers/soils.yaml)
kind: soil_bed
rover: exomars
soil: lunar_soil
load_n: 185
wheel_rate_radps: 0.5
slips: [0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6]
settle_s: 2
average_s: 1
tolerance_percent: 3
