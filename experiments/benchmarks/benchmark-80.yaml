# benchmark-80: the stand-in for the paper's 80 SUNCG / Matterport3D scenes (DESIGN section 8).
# 80 procedural apartments (apartment:SEED:AREA, seeds 1001-1080 fixed) whose floor areas are spread
# over 35-300 m^2 geometrically (the paper gives the range, not the histogram; most of its scenes are
# flats of under 120 m^2, so the small end is denser);
# then the two fixed stand-ins for the paper's test scenes, the two hand-made scenes of the robot-count
# study, and the real Gazebo worlds from the shared data folder (shared: = ../shared/data by default,
# or $OMTSCAN_SHARED_DATA). Regenerate the apartment list with the formula in the comment below.
#   area_i = round(35 * (300 / 35) ** (i / 79)),  i = 0..79,  seed_i = 1001 + i
name: benchmark-80
description: "80 procedural apartments over 35-300 m^2, the stand-ins, the hand-made scenes and the real worlds"
scenes:
  - apartment:1001:35
  - apartment:1002:36
  - apartment:1003:37
  - apartment:1004:38
  - apartment:1005:39
  - apartment:1006:40
  - apartment:1007:41
  - apartment:1008:42
  - apartment:1009:44
  - apartment:1010:45
  - apartment:1011:46
  - apartment:1012:47
  - apartment:1013:49
  - apartment:1014:50
  - apartment:1015:51
  - apartment:1016:53
  - apartment:1017:54
  - apartment:1018:56
  - apartment:1019:57
  - apartment:1020:59
  - apartment:1021:60
  - apartment:1022:62
  - apartment:1023:64
  - apartment:1024:65
  - apartment:1025:67
  - apartment:1026:69
  - apartment:1027:71
  - apartment:1028:73
  - apartment:1029:75
  - apartment:1030:77
  - apartment:1031:79
  - apartment:1032:81
  - apartment:1033:84
  - apartment:1034:86
  - apartment:1035:88
  - apartment:1036:91
  - apartment:1037:93
  - apartment:1038:96
  - apartment:1039:98
  - apartment:1040:101
  - apartment:1041:104
  - apartment:1042:107
  - apartment:1043:110
  - apartment:1044:113
  - apartment:1045:116
  - apartment:1046:119
  - apartment:1047:122
  - apartment:1048:126
  - apartment:1049:129
  - apartment:1050:133
  - apartment:1051:136
  - apartment:1052:140
  - apartment:1053:144
  - apartment:1054:148
  - apartment:1055:152
  - apartment:1056:156
  - apartment:1057:160
  - apartment:1058:165
  - apartment:1059:169
  - apartment:1060:174
  - apartment:1061:179
  - apartment:1062:184
  - apartment:1063:189
  - apartment:1064:194
  - apartment:1065:200
  - apartment:1066:205
  - apartment:1067:211
  - apartment:1068:216
  - apartment:1069:222
  - apartment:1070:229
  - apartment:1071:235
  - apartment:1072:241
  - apartment:1073:248
  - apartment:1074:255
  - apartment:1075:262
  - apartment:1076:269
  - apartment:1077:276
  - apartment:1078:284
  - apartment:1079:292
  - apartment:1080:300
  # the paper's two test scenes, re-made by hand (about 110 and 125 m^2)
  - builtin:suncg1_like
  - builtin:mp3d1_like
  # the robot-count study's scenes (Fig. 13)
  - builtin:narrow_cross
  - builtin:empty_square
  # real indoor Gazebo worlds (recorded as failed runs when the shared data is absent)
  - shared:worlds/aws_small_house/worlds/small_house.world
  - shared:worlds/turtlebot3/worlds/turtlebot3_house.world
  - shared:worlds/turtlebot3/worlds/turtlebot3_world.world
