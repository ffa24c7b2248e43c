# bearing: outer-ring FE, CMS, balls, contact geometry, statics, modes, Newmark, FRF;
# bearing_sim: the command-line tool on top.
add_library(bearing
  # configuration, kinematics, rigid-ring statics, contact analysis, command line
  bearing_config.cpp
  kinematics.cpp
  rigid_ring.cpp
  contact_analysis.cpp
  app.cpp)
target_include_directories(bearing PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bearing
  PUBLIC common Eigen3::Eigen ehlb::options
  PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)

add_executable(bearing_sim main.cpp)
target_link_libraries(bearing_sim PRIVATE bearing ehlb::options)
