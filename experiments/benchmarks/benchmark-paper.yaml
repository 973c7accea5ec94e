# benchmark-paper: the fixed 20-scene subset of benchmark-80 that the `paper` profiles run (issue
# 21), chosen to span its areas: apartments i = round(k * 79 / 19), k = 0..19, of the formula in
# benchmark-80.yaml (35, 39, 44, 49, 56, 62, 69, 77, 86, 96, 110, 122, 136, 152, 169, 189, 216,
# 241, 269 and 300 m^2), then the four reference scenes (the paper's two test-scene stand-ins and
# the two real Gazebo houses).
name: benchmark-paper
description: "20 apartments spanning benchmark-80's 35-300 m^2, and the four reference scenes"
scenes:
  - apartment:1001:35
  - apartment:1005:39
  - apartment:1009:44
  - apartment:1013:49
  - apartment:1018:56
  - apartment:1022:62
  - apartment:1026:69
  - apartment:1030:77
  - apartment:1034:86
  - apartment:1038:96
  - apartment:1043:110
  - apartment:1047:122
  - apartment:1051:136
  - apartment:1055:152
  - apartment:1059:169
  - apartment:1063:189
  - apartment:1068:216
  - apartment:1072:241
  - apartment:1076:269
  - apartment:1080:300
  - builtin:suncg1_like
  - builtin:mp3d1_like
  - shared:worlds/aws_small_house/worlds/small_house.world
  - shared:worlds/turtlebot3/worlds/turtlebot3_house.world
