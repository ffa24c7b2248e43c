# bearing: outer-ring FE, CMS, balls, contact geometry, statics, modes, Newmark, FRF;
# bearing_sim: the command-line tool on top.
