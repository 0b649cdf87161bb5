// Adam's state in a torch archive by parameter index, so that the same state is the same bytes:
// torch's Optimizer::save keys each parameter's state by its TensorImpl's address and writes
// the states in the order of a hash map of those addresses, which differ from run to run.
#pragma once

#include <torch/torch.h>

namespace lagea::learn {

// The key torch's optimizers file a parameter's state under (Optimizer::state()).
std::string adam_state_key(const at::Tensor& param);

// Each parameter's step and moments under "<index>.<name>" (parameters without state yet are
// left out). The options are not written: they come from the config.
void save_adam(const torch::optim::Adam& adam, torch::serialize::OutputArchive& out);
// The state save_adam wrote, onto the same parameters in the same order.
void load_adam(torch::optim::Adam& adam, torch::serialize::InputArchive& in);

}  // namespace lagea::learn
