# The stability matrix (issue 13): stability_matrix.py runs each case of a row group (small
# LIGGGHTS inputs it writes, coupled runs with uniform_gas_peer or a short pcddFoam run),
# classifies the outcome against the case's expectation with checks from independent physics
# (energy bounded by the initial energy + the work of gravity, momentum of a collision without
# gravity, closed-form relaxation and terminal velocities, each drag law finite from packing to
# 1 (its values are tests/core/test_drag_laws.cpp's), the start-up error naming the limit, the value and the largest safe setting) and writes a results
# JSON per group; render_table.py turns them into doc/stability.md. Each group is one ctest of
# seconds.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(_work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(_results ${CMAKE_CURRENT_BINARY_DIR}/results)

add_executable(pcdd_stability_drag_probe drag_probe.cpp)
target_link_libraries(pcdd_stability_drag_probe PRIVATE pcdd::core pcdd_warnings)

set(_exes --liggghts $<TARGET_FILE:pcdd-liggghts> --peer $<TARGET_FILE:uniform_gas_peer>
    --drag-probe $<TARGET_FILE:pcdd_stability_drag_probe>)
set(_env "")
if(TARGET pcddFoam)
  list(APPEND _exes --foam $<TARGET_FILE:pcddFoam>)
  set(_env "${OpenFOAM_RUNTIME_ENV};PATH=${OpenFOAM_BIN_DIR}:$ENV{PATH}")
endif()

# group: TIMEOUT (a hang guard, >= 10x the group's run time)
set(_groups contact:120 timestep:120 size:120 drag:120 porosity:120 hamaker:120 overlap:120
    misc:120)
if(TARGET pcddFoam)
  list(APPEND _groups inlet:120)
endif()
foreach(entry IN LISTS _groups)
  string(REPLACE ":" ";" entry "${entry}")
  list(GET entry 0 group)
  list(GET entry 1 timeout)
  add_test(NAME stability.${group}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/stability_matrix.py ${group}
            ${_exes} --work ${_work}/${group} --results ${_results})
  set_tests_properties(stability.${group} PROPERTIES LABELS stability TIMEOUT ${timeout}
    FIXTURES_SETUP stability_results)
  if(_env)
    set_tests_properties(stability.${group} PROPERTIES ENVIRONMENT "${_env}")
  endif()
endforeach()
if(TARGET pcddFoam)
  # One case runs pcddFoam on 2 ranks (mpirun -np 2).
  set_tests_properties(stability.inlet PROPERTIES PROCESSORS 2)
endif()

# The table of doc/stability.md rendered from this build's results (into the build folder; copy
# it to doc/ with render_table.py RESULTS doc/stability.md when the results change).
add_test(NAME stability.table
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/render_table.py ${_results}
          ${CMAKE_CURRENT_BINARY_DIR}/stability.md)
set_tests_properties(stability.table PROPERTIES LABELS stability TIMEOUT 60
  FIXTURES_REQUIRED stability_results)
