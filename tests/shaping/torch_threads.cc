// One intra-op thread for every test: the machine is shared and the tensors are tiny.
#include <ATen/Parallel.h>
#include <gtest/gtest.h>

namespace {

class OneTorchThread : public ::testing::Environment {
 public:
  void SetUp() override { at::set_num_threads(1); }
};

const auto* const kEnvironment = ::testing::AddGlobalTestEnvironment(new OneTorchThread);

}  // namespace
