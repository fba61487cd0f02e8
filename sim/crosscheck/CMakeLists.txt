# crosscheck: the Box2D cross-check of projectile settling. The only target
# that links Box2D; nothing else in sim/ includes it.
find_package(box2d 2.4 REQUIRED)
add_library(crater_box2d box2d_settling.cpp)
target_include_directories(crater_box2d PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crater_box2d PUBLIC crater_sim PRIVATE crater_warnings box2d::box2d)
