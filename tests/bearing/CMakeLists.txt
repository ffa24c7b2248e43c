# Tests of the bearing library and the bearing_sim tool.
