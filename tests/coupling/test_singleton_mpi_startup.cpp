// default_singleton_mpi_startup (pcdd/coupling/singleton_mpi_startup.hpp): the Open MPI start-up
// defaults of a program started without a launcher, the user's values kept, nothing under one.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "pcdd/coupling/singleton_mpi_startup.hpp"

namespace {

const char* const kSet[] = {"OMPI_MCA_ess_singleton_isolated", "OMPI_MCA_pml", "OMPI_MCA_btl"};
const char* const kLaunchers[] = {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"};

std::string value(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "(unset)";
}

class SingletonMpiStartup : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* n : kSet) ::unsetenv(n);
    for (const char* n : kLaunchers) ::unsetenv(n);
  }
  void TearDown() override { SetUp(); }
};

TEST_F(SingletonMpiStartup, WithoutALauncherSetsTheThreeDefaults) {
  EXPECT_EQ(pcdd::coupling::default_singleton_mpi_startup(), 3);
  EXPECT_EQ(value("OMPI_MCA_ess_singleton_isolated"), "1");
  EXPECT_EQ(value("OMPI_MCA_pml"), "ob1");
  EXPECT_EQ(value("OMPI_MCA_btl"), "self");
  EXPECT_EQ(pcdd::coupling::default_singleton_mpi_startup(), 0);  // already set: nothing more
}

TEST_F(SingletonMpiStartup, TheUsersValueWins) {
  ::setenv("OMPI_MCA_pml", "ucx", 1);
  EXPECT_EQ(pcdd::coupling::default_singleton_mpi_startup(), 2);
  EXPECT_EQ(value("OMPI_MCA_pml"), "ucx");
  EXPECT_EQ(value("OMPI_MCA_btl"), "self");
}

TEST_F(SingletonMpiStartup, UnderALauncherNothingIsSet) {
  for (const char* launcher : kLaunchers) {
    ::setenv(launcher, "2", 1);
    EXPECT_EQ(pcdd::coupling::default_singleton_mpi_startup(), 0) << launcher;
    for (const char* n : kSet) EXPECT_EQ(value(n), "(unset)") << launcher << ": " << n;
    ::unsetenv(launcher);
  }
}

}  // namespace
