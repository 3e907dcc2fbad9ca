// Every sim test fails on any MuJoCo warning or error: the hooks are installed for the whole binary.
// (sim/mujoco_messages.h chains to these hooks, so warnings inside a simulation fail the test too.)
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

namespace {

void failOnWarning(const char* msg) { ADD_FAILURE() << "MuJoCo warning: " << msg; }
void failOnError(const char* msg) {
  ADD_FAILURE() << "MuJoCo error: " << msg;
  throw std::runtime_error(std::string("MuJoCo error: ") + msg);
}

class MujocoHooks : public ::testing::Environment {
 public:
  void SetUp() override {
    mju_user_warning = failOnWarning;
    mju_user_error = failOnError;
  }
  void TearDown() override {
    mju_user_warning = nullptr;
    mju_user_error = nullptr;
  }
};

const auto* const kRegistered = ::testing::AddGlobalTestEnvironment(new MujocoHooks);

}  // namespace
