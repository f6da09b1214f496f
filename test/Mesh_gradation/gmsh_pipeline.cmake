# The gmsh pipeline of examples/Mesh_gradation/gmsh_background_field.cpp, run by CTest (test gmsh_pipeline):
#   1. gmsh meshes examples/Mesh_gradation/gmsh_layer.geo (the background mesh);
#   2. gmsh_background_field grades the layer's size field on it and writes it as MSH 4.1
#      views, raw and graded;
#   3. gmsh remeshes the geometry with each view as its background mesh;
# then gmsh_background_field checks the two results (layer resolved, sizes followed).
# Arguments: -DTOOL=<gmsh_background_field> -DGEO=<.geo> -DWORK=<directory>.
# gmsh is looked for here, when the test runs: without it the test is skipped (exit 77).
cmake_minimum_required(VERSION 3.19)
find_program(GMSH gmsh)
if(NOT GMSH)
  message("gmsh not found: test skipped (apt-get install gmsh)")
  cmake_language(EXIT 77)
endif()
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
function(run)
  string(JOIN " " line ${ARGN})
  message("${line}")
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${WORK} RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed (${status}): ${line}")
  endif()
endfunction()
run(${GMSH} ${GEO} -2 -v 1 -format mesh -o background.mesh)
run(${TOOL} grade background.mesh .)
foreach(field raw graded)
  run(${GMSH} ${GEO} -2 -v 1 -setnumber view_only 1 -bgm ${field}_size.msh -format mesh -o remeshed_${field}.mesh)
endforeach()
run(${TOOL} check background.mesh remeshed_raw.mesh remeshed_graded.mesh)
