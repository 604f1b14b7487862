# rg1_scene: the scene file loader, the OBJ reader, the built-in meshes and the scene matrices.
add_library(rg1_scene STATIC
  error.cpp
  json.cpp
  loader.cpp
  meshes.cpp
  obj.cpp
  scene_math.cpp)
target_include_directories(rg1_scene PUBLIC ${PROJECT_SOURCE_DIR})
# GLM is public: scene.h hands out glm vectors and matrices.
target_link_libraries(rg1_scene PUBLIC PkgConfig::GLM PRIVATE rg1_input rg1_options)
