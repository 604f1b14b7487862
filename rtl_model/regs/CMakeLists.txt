# The register map: rg1_regs.json is the one description; gen_regs.py turns it into the driver
# header, the chip's decode table, a SystemVerilog package and the Markdown reference.
set(RG1_REGS_SPEC ${CMAKE_CURRENT_SOURCE_DIR}/rg1_regs.json)
set(RG1_GEN_DIR ${PROJECT_BINARY_DIR}/gen)
set(RG1_REGS_OUTPUTS
  ${RG1_GEN_DIR}/rg1/regs.h ${RG1_GEN_DIR}/rg1/regs_limits.h ${RG1_GEN_DIR}/rg1/regs_table.cpp
  ${RG1_GEN_DIR}/rg1_regs_pkg.sv ${RG1_GEN_DIR}/registers.md)
add_custom_command(
  OUTPUT ${RG1_REGS_OUTPUTS}
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gen_regs.py ${RG1_REGS_SPEC}
          --out ${RG1_GEN_DIR}
  DEPENDS ${RG1_REGS_SPEC} ${CMAKE_CURRENT_SOURCE_DIR}/gen_regs.py
  COMMENT "Generating the register map views from rg1_regs.json")
add_custom_target(rg1_regs_gen DEPENDS ${RG1_REGS_OUTPUTS})
set(RG1_REGS_SV_PKG ${RG1_GEN_DIR}/rg1_regs_pkg.sv PARENT_SCOPE)

add_library(rg1_regs STATIC reg_info.cpp ${RG1_GEN_DIR}/rg1/regs_table.cpp)
add_dependencies(rg1_regs rg1_regs_gen)
target_include_directories(rg1_regs PUBLIC ${PROJECT_SOURCE_DIR} ${RG1_GEN_DIR})
target_link_libraries(rg1_regs PRIVATE rg1_options)

# The checked-in docs/registers.md must equal what the spec generates.
add_test(NAME Regs.DocsUpToDate
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gen_regs.py ${RG1_REGS_SPEC}
          --check ${PROJECT_SOURCE_DIR}/docs/registers.md)
