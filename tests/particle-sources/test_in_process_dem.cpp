// pcddFoam's loader of the in-process DEM library (pcdd/foam/in_process_dem.hpp): the library
// built here loads and has its entry point; no library, a missing file and a library without
// the entry point are each a CouplingError that names what is wrong. (Running a DEM through
// it is openfoam_coupling.inprocess-*: pcddFoam with LIGGGHTS inside, bitwise = the socket.)
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "pcdd/coupling/coupling_error.hpp"
#include "pcdd/foam/in_process_dem.hpp"

namespace {

using pcdd::coupling::CouplingError;
using pcdd::foam::InProcessDem;

std::string message_of(const std::string& library) {
  try {
    InProcessDem dem(library);
  } catch (const CouplingError& e) {
    return e.what();
  }
  return "";
}

TEST(InProcessDem, TheLibraryBuiltHereLoads) {
  unsetenv("PCDD_IN_PROCESS_LIBRARY");
  const std::string built = pcdd::foam::in_process_dem_library();
  if (built.empty()) GTEST_SKIP() << "built without LIGGGHTS: no in-process DEM library";
  EXPECT_EQ(message_of(built), "");
}

TEST(InProcessDem, TheEnvironmentChoosesAnotherLibrary) {
  setenv("PCDD_IN_PROCESS_LIBRARY", "/opt/elsewhere/libdem.so", 1);
  EXPECT_EQ(pcdd::foam::in_process_dem_library(), "/opt/elsewhere/libdem.so");
  unsetenv("PCDD_IN_PROCESS_LIBRARY");
}

TEST(InProcessDem, NoLibraryIsAnErrorThatSaysWhy) {
  const std::string m = message_of("");
  EXPECT_NE(m.find("built without LIGGGHTS"), std::string::npos) << m;
  EXPECT_NE(m.find("type socket"), std::string::npos) << m;
}

TEST(InProcessDem, AMissingFileIsAnErrorNamingIt) {
  const std::string m = message_of("/nonexistent/libpcdd_in_process.so");
  EXPECT_NE(m.find("'/nonexistent/libpcdd_in_process.so' cannot be loaded"), std::string::npos)
      << m;
}

TEST(InProcessDem, ALibraryWithoutTheEntryPointIsRefused) {
  const std::string m = message_of("libm.so.6");
  EXPECT_NE(m.find("is not an in-process DEM library"), std::string::npos) << m;
  EXPECT_NE(m.find("pcdd_run_dem_in_process"), std::string::npos) << m;
}

}  // namespace
