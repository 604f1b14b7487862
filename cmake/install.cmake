# The driver kit: `cmake --install build --prefix P` puts the headers, the static libraries, a
# CMake package (find_package(RG1): RG1::driver, RG1::functional, RG1::approx) and pkg-config
# files (rg1.pc: driver + functional chip; rg1-approx.pc: + the approx chip) under P.
# Included last from the top-level CMakeLists.txt, when every target exists.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(RG1_KIT_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/rg1)
set(RG1_KIT_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/RG1)

# The libraries a kit program links, with the names it sees them by (RG1::<name>), and what
# they depend on; rg1_options travels along only as a link-only entry of the others.
set(RG1_KIT_TARGETS
  rg1_driver:driver rg1_functional:functional rg1_approx:approx
  rg1_regs:regs rg1_core:core rg1_sc:sc rg1_sc_costs:sc_costs rg1_mem:mem rg1_traces:traces rg1_options:options)
set(RG1_KIT_LIBS "")
foreach(entry ${RG1_KIT_TARGETS})
  string(REPLACE ":" ";" pair ${entry})
  list(GET pair 0 target)
  list(GET pair 1 name)
  list(APPEND RG1_KIT_LIBS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  # The build tree's include directories are source paths; installed, everything is under one.
  get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
  if(dirs)
    set(kit_dirs "")
    foreach(d ${dirs})
      list(APPEND kit_dirs "$<BUILD_INTERFACE:${d}>")
    endforeach()
    list(APPEND kit_dirs "$<INSTALL_INTERFACE:${RG1_KIT_INCLUDEDIR}>")
    set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${kit_dirs}")
  endif()
endforeach()

install(TARGETS ${RG1_KIT_LIBS} EXPORT RG1Targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${RG1_KIT_INCLUDEDIR})
install(EXPORT RG1Targets NAMESPACE RG1:: DESTINATION ${RG1_KIT_CMAKEDIR})

# Headers keep their paths, so a kit program includes "driver/device.h" as the tree does.
foreach(dir driver platform rtl_model/chip rtl_model/core rtl_model/mem rtl_model/sc)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${RG1_KIT_INCLUDEDIR}/${dir} FILES_MATCHING PATTERN "*.h")
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/rtl_model/regs/reg_info.h DESTINATION ${RG1_KIT_INCLUDEDIR}/rtl_model/regs)
install(FILES ${PROJECT_BINARY_DIR}/gen/rg1/regs.h DESTINATION ${RG1_KIT_INCLUDEDIR}/rg1)
install(FILES ${PROJECT_SOURCE_DIR}/docs/driver.md ${PROJECT_SOURCE_DIR}/docs/registers.md
  DESTINATION ${CMAKE_INSTALL_DOCDIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/RG1Config.cmake.in
  ${PROJECT_BINARY_DIR}/kit/RG1Config.cmake INSTALL_DESTINATION ${RG1_KIT_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/kit/RG1ConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/kit/RG1Config.cmake ${PROJECT_BINARY_DIR}/kit/RG1ConfigVersion.cmake
  DESTINATION ${RG1_KIT_CMAKEDIR})

foreach(pc rg1 rg1-approx)
  configure_file(${CMAKE_CURRENT_LIST_DIR}/${pc}.pc.in ${PROJECT_BINARY_DIR}/kit/${pc}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/kit/${pc}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endforeach()
