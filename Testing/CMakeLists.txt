# SPDX-License-Identifier: BSD-3-Clause
# ctest: Core unit tests (Testing/Core, linking the algorithm alone), C++
# tests of the VTK layer (Testing/Cxx) and pvpython tests (Testing/Python).
# Every Python test is a standalone pvpython script; the environment below
# tells it where the build and the shipped data are.
find_program(PVPYTHON_EXECUTABLE pvpython REQUIRED)
find_program(PARAVIEW_EXECUTABLE paraview)

set(crystalmesh_test_env
  "PYTHONPATH=${CMAKE_BINARY_DIR}/${CRYSTALMESH_PYTHON_DIR}:${CMAKE_CURRENT_SOURCE_DIR}/Python/lib"
  "CRYSTALMESH_PLUGIN=$<TARGET_FILE:CrystalMesh>"
  "CRYSTALMESH_BIN=$<TARGET_FILE:crystalmesh>"
  "CRYSTALMESH_DATA=${CMAKE_SOURCE_DIR}/Data"
  "CRYSTALMESH_BASELINE=${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline"
  "CRYSTALMESH_SOURCE=${CMAKE_SOURCE_DIR}"
  "VTK_SMP_MAX_THREADS=2")
# The MPI test's program (crystalmesh-mpi, run by mpirun).
list(APPEND crystalmesh_test_env
  "CRYSTALMESH_MPI_BIN=$<TARGET_FILE:crystalmesh-mpi>")
# The deformation test's CLI (issue 8).
list(APPEND crystalmesh_test_env
  "CRYSTALMESH_DEFORM_BIN=$<TARGET_FILE:crystalmesh-deform>")
# The virtual environment with meshio (scripts/setup-venv.sh) that
# test_writers.py reads every writer's output back with.
list(APPEND crystalmesh_test_env
  "CRYSTALMESH_MESHIO_PYTHON=${CMAKE_BINARY_DIR}/venv/bin/python")

add_subdirectory(Core)
add_subdirectory(Cxx)

# crystalmesh_python_test(NAME script.py [LABELS ...])
function(crystalmesh_python_test name script)
  set(workdir "${CMAKE_CURRENT_BINARY_DIR}/work/${name}")
  file(MAKE_DIRECTORY "${workdir}")
  add_test(NAME "Python.${name}"
    COMMAND "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
            "${CMAKE_CURRENT_SOURCE_DIR}/Python/${script}" ${ARGN}
    WORKING_DIRECTORY "${workdir}")
  set_tests_properties("Python.${name}" PROPERTIES
    ENVIRONMENT "${crystalmesh_test_env}"
    TIMEOUT 600)
endfunction()

file(GLOB crystalmesh_python_tests RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}/Python"
  "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_*.py")
list(REMOVE_ITEM crystalmesh_python_tests "test_refine.py" "test_fuzz_soups.py" "test_open_surfaces.py"
  "test_stress_shapes.py" "test_materials.py")
foreach (script IN LISTS crystalmesh_python_tests)
  get_filename_component(name "${script}" NAME_WE)
  string(REGEX REPLACE "^test_" "" name "${name}")
  crystalmesh_python_test("${name}" "${script}")
endforeach ()
set_tests_properties(Python.mpi PROPERTIES COST 200) # (COST: see the fuzz tests below)
# Several materials: the phantoms, and the other cases, side by side.
crystalmesh_python_test("materials_phantoms" "test_materials.py" phantoms)
crystalmesh_python_test("materials" "test_materials.py" others)
# Several materials compressed by the physics methods, beside Python.materials.
crystalmesh_python_test("materials_physics" "test_materials.py" nested_mass_spring nested_fem
  halves_mass_spring halves_fem)
# Every kind of surface a user brings, made procedurally: two halves.
crystalmesh_python_test("open_surfaces_a" "test_open_surfaces.py" bunny_holes cup overlapping
  flipped_part nested_hollow scaled scaled_soup newell_teapot sheet_refused)
crystalmesh_python_test("open_surfaces_b" "test_open_surfaces.py" misoriented
  duplicated_degenerate_nonmanifold soup_welded soup_gaps many_pieces teapot_open_shells
  spot_uv_seams scaled_bunny scaled_soups)
# 100 random soups held to issue 15's limits at --cells 32 (quality and the
# winding number's volume), in two halves that run side by side, and the six
# seeds of 100-199 that missed a limit at an earlier stop (140, 146, 150, 159,
# 161, 187: creases, slits and slabs finer than the lattice), as regression
# cases. All 200 (0-199) take twice as long, more than the CI's budget
# allows with the mend and relax turns: scripts/fuzz_soups.py --count 200
# runs them (Documentation/surfaces.md has the figures of each stop).
crystalmesh_python_test("fuzz_soups_a" "test_fuzz_soups.py" --cells 32 --limits 0 50)
crystalmesh_python_test("fuzz_soups_b" "test_fuzz_soups.py" --cells 32 --limits 50 50)
crystalmesh_python_test("fuzz_soups_c" "test_fuzz_soups.py" --cells 32 --limits
  --seeds 140 146 150 159 161 187)
# (COST: ctest -j starts the costliest tests first, so on a fresh build, with no
# timings recorded yet, the long ones do not end the run alone.)
set_tests_properties(Python.fuzz_soups_a Python.fuzz_soups_b Python.fuzz_soups_c
  PROPERTIES TIMEOUT 1800 COST 500)
# 100 random procedural shapes at random resolutions held to issue 17's
# quality limits, in two halves; none may miss them.
crystalmesh_python_test("stress_shapes_a" "test_stress_shapes.py" 0 50)
crystalmesh_python_test("stress_shapes_b" "test_stress_shapes.py" 50 50)
set_tests_properties(Python.stress_shapes_a Python.stress_shapes_b PROPERTIES TIMEOUT 1200 COST 250)
# Refinement at --cells 16 --levels 3 makes 1-2 million tets per shape and its
# independent checks take minutes each: one test per shape.
foreach (shape IN ITEMS bunny.ply dragon.ply elephant.off eight.off)
  get_filename_component(name "${shape}" NAME_WE)
  crystalmesh_python_test("refine_${name}" "test_refine.py" "${shape}")
endforeach ()

# The GUI smoke test runs the real paraview client (under xvfb-run in
# scripts/test.sh) and lists every CrystalMesh proxy.
if (PARAVIEW_EXECUTABLE)
  set(workdir "${CMAKE_CURRENT_BINARY_DIR}/work/gui_smoke")
  file(MAKE_DIRECTORY "${workdir}")
  add_test(NAME GUI.smoke
    COMMAND "${PVPYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/gui/run_gui_smoke.py"
            "${PARAVIEW_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/gui/gui_smoke.py"
            "${CMAKE_SOURCE_DIR}/Plugin"
    WORKING_DIRECTORY "${workdir}")
  set_tests_properties(GUI.smoke PROPERTIES ENVIRONMENT "${crystalmesh_test_env}" TIMEOUT 300)

  # The GUI opens Data/bunny.ply, applies Crystalline Mesher with its defaults
  # and compares a screenshot with Testing/Data/Baseline/gui_mesher.png.
  set(workdir "${CMAKE_CURRENT_BINARY_DIR}/work/gui_mesher")
  file(MAKE_DIRECTORY "${workdir}")
  add_test(NAME GUI.mesher_screenshot
    COMMAND "${PVPYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/gui/run_gui_mesher.py"
            "${PARAVIEW_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/gui/gui_mesher.py"
    WORKING_DIRECTORY "${workdir}")
  set_tests_properties(GUI.mesher_screenshot PROPERTIES ENVIRONMENT "${crystalmesh_test_env}" TIMEOUT 600)

  # The GUI opens Data/liver.mha, a label image, applies Crystalline Mesher
  # with its defaults (every label a material) and compares a screenshot of
  # a clip coloured by Material with Testing/Data/Baseline/gui_materials.png.
  set(workdir "${CMAKE_CURRENT_BINARY_DIR}/work/gui_materials")
  file(MAKE_DIRECTORY "${workdir}")
  add_test(NAME GUI.materials_screenshot
    COMMAND "${PVPYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/gui/run_gui_materials.py"
            "${PARAVIEW_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/gui/gui_materials.py"
    WORKING_DIRECTORY "${workdir}")
  set_tests_properties(GUI.materials_screenshot PROPERTIES ENVIRONMENT "${crystalmesh_test_env}" TIMEOUT 900)

  # The GUI creates every proxy of the plugin and runs README's paths, and
  # no error or warning reaches its Output Messages (the GUI issue).
  # It opens the .vdb Cxx.TestVDBLevelSetReader writes.
  set(workdir "${CMAKE_CURRENT_BINARY_DIR}/work/gui_messages")
  file(MAKE_DIRECTORY "${workdir}")
  add_test(NAME GUI.messages
    COMMAND "${PVPYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/gui/run_gui_messages.py"
            "${PARAVIEW_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/gui/gui_messages.py"
            "${CMAKE_SOURCE_DIR}/Plugin" "${CMAKE_CURRENT_BINARY_DIR}/Cxx/sphere.vdb"
    WORKING_DIRECTORY "${workdir}")
  set_tests_properties(GUI.messages PROPERTIES ENVIRONMENT "${crystalmesh_test_env}" TIMEOUT 900
    FIXTURES_REQUIRED vdb_sphere)
endif ()

# Every example script (Examples/*.py but its helper examplelib.py) runs as a
# test, Example.NAME: it asserts on its own result and exits non-zero when an
# assertion fails. Its meshes and its picture go to the test's work folder.
file(GLOB crystalmesh_examples RELATIVE "${CMAKE_SOURCE_DIR}/Examples" "${CMAKE_SOURCE_DIR}/Examples/*.py")
# (mesh_in_parallel.py runs under mpirun and pvbatch, in Python.mpi.)
list(REMOVE_ITEM crystalmesh_examples "examplelib.py" "mesh_in_parallel.py")
foreach (script IN LISTS crystalmesh_examples)
  get_filename_component(name "${script}" NAME_WE)
  set(workdir "${CMAKE_CURRENT_BINARY_DIR}/work/example_${name}")
  file(MAKE_DIRECTORY "${workdir}")
  add_test(NAME "Example.${name}"
    COMMAND "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
            "${CMAKE_SOURCE_DIR}/Examples/${script}" "${workdir}" --pictures "${workdir}/pictures"
    WORKING_DIRECTORY "${workdir}")
  set_tests_properties("Example.${name}" PROPERTIES
    ENVIRONMENT "${crystalmesh_test_env}"
    TIMEOUT 600)
endforeach ()

# pvbatch finds the plugin through PV_PLUGIN_PATH alone.
find_program(PVBATCH_EXECUTABLE pvbatch)
if (PVBATCH_EXECUTABLE)
  add_test(NAME Python.pvbatch_plugin_path
    COMMAND "${PVBATCH_EXECUTABLE}" --force-offscreen-rendering
            "${CMAKE_CURRENT_SOURCE_DIR}/Python/pvbatch/plugin_path.py")
  set_tests_properties(Python.pvbatch_plugin_path PROPERTIES
    ENVIRONMENT "${crystalmesh_test_env};PV_PLUGIN_PATH=$<TARGET_FILE_DIR:CrystalMesh>"
    TIMEOUT 300)
endif ()
