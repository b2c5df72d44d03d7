# Integration checks of the OpenFOAM gas solver pcddFoam (issue 4). Each check is one run of
# of_check.py: it copies a small case from cases/, runs stock OpenFOAM tools and pcddFoam, and
# compares with an independent reference (stock pimpleFoam, analytic Poiseuille, Ergun and
# Wen-Yu correlations, conservation laws, a serial run). Every case takes seconds.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(_pcdd_of_checks
  channel_vs_pimpleFoam   # porosity 1, no particles: same fields as stock pimpleFoam
  channel_poiseuille      # plane Poiseuille profile within 1 %
  bed3D_Ergun             # packed bed, eps 0.45: pressure drop within 2 % of Ergun
  bed3D_WenYu             # the same with Wen-Yu against its closed form
  bed3D_GidaspowSwitch    # Gidaspow, switchPorosity 0.4 (GidaspowCoeffs): Wen-Yu's closed form, not Ergun's
  bed2D_Ergun             # quasi-2D bed (2D -> 3D porosity convention) vs the force balance on its spheres
  bed2D_kernel            # drag fed the kernel porosity = hand computation
  randomBed_conservation  # drag sums, solid volume, gas flux in = out
  log_interval            # logInterval 3: the every-step log's blocks of the logged steps, same fields
  randomBed_parallel      # mpirun -np 2 = serial (quasi-2D)
  randomBed3D_parallel    # mpirun -np 2 = serial (3D, sampled overlaps)
)
# Bad input: each must stop with a FatalIOError naming the entry/file, nothing written.
set(_pcdd_of_bad
  unknownDragLaw missingDragModel missingSlabThickness negativeSlabThickness
  badParticleSourceType missingParticleFile badParticleColumns badParticleNumber
  negativeDiameter badPorosityOption missingRho badMomentumInterpolation alphaMinOutOfRange
  logIntervalZero misspeltTopLevelEntry misspeltCoeffsEntry
  misspeltParticleSourceEntryNone misspeltParticleSourceEntryFile
  misspeltParticleSourceEntrySocket misspeltParticleSourceEntryInProcess
  kernelPorosityWithoutH kernelPorosityLambdaAndFill kernelNegativeH
  unknownDragCoefficient dragCoefficientOutOfRange
)
foreach(bad IN LISTS _pcdd_of_bad)
  list(APPEND _pcdd_of_checks bad_${bad})
endforeach()

foreach(check IN LISTS _pcdd_of_checks)
  add_test(NAME openfoam.${check}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/of_check.py
            --solver $<TARGET_FILE:pcddFoam>
            --cases ${CMAKE_CURRENT_SOURCE_DIR}/cases
            --work ${CMAKE_CURRENT_BINARY_DIR}/work/${check}
            ${check})
  # v1912 finds its etc/ through WM_PROJECT_DIR (see cmake/FindOpenFOAM.cmake).
  set_tests_properties(openfoam.${check} PROPERTIES
    ENVIRONMENT "${OpenFOAM_RUNTIME_ENV};PATH=${OpenFOAM_BIN_DIR}:$ENV{PATH}"
    LABELS openfoam TIMEOUT 300)
endforeach()
# Shared-memory transport without cross-memory attach (often not permitted in containers).
set_tests_properties(openfoam.randomBed_parallel openfoam.randomBed3D_parallel PROPERTIES
  PROCESSORS 2 ENVIRONMENT "${OpenFOAM_RUNTIME_ENV};PATH=${OpenFOAM_BIN_DIR}:$ENV{PATH};OMPI_MCA_btl_vader_single_copy_mechanism=none")

# The direct pressure solver (bandedLDLT) against stock PCG converged to 1e-14, on the riser's
# gas case with a fixed bed; refused on a decomposed case.
add_test(NAME openfoam.linear_solver_bandedLDLT
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/linear_solver_check.py
          ${PROJECT_SOURCE_DIR}/tutorials/microRiser ${CMAKE_CURRENT_BINARY_DIR}/work/linear_solver
          $<TARGET_FILE:pcddFoam>)
set_tests_properties(openfoam.linear_solver_bandedLDLT PROPERTIES PROCESSORS 2
  ENVIRONMENT "${OpenFOAM_RUNTIME_ENV};PATH=${OpenFOAM_BIN_DIR}:$ENV{PATH};OMPI_MCA_btl_vader_single_copy_mechanism=none"
  LABELS openfoam TIMEOUT 300)

# Unit test of the particle file reader (plain C++, no OpenFOAM at run time).
add_executable(openfoam_test_file_particle_source test_file_particle_source.cpp)
target_link_libraries(openfoam_test_file_particle_source PRIVATE
  pcdd::foam_particles GTest::gtest_main pcdd_warnings)
gtest_discover_tests(openfoam_test_file_particle_source TEST_PREFIX "openfoam."
  DISCOVERY_TIMEOUT 60 PROPERTIES LABELS openfoam)

# Unit test of the concurrent scheme's look-ahead (gasAtLastParticles: matching by id).
add_executable(openfoam_test_gas_at_last_particles test_gas_at_last_particles.cpp)
target_link_libraries(openfoam_test_gas_at_last_particles PRIVATE
  pcdd::foam_coupling GTest::gtest_main)
# One ctest for the binary: OpenFOAM's start-up needs its etc/ (the environment below), which a
# discovery run at build time would not have.
add_test(NAME openfoam.gas_at_last_particles COMMAND openfoam_test_gas_at_last_particles)
set_tests_properties(openfoam.gas_at_last_particles PROPERTIES
  ENVIRONMENT "${OpenFOAM_RUNTIME_ENV}" LABELS openfoam TIMEOUT 60)
