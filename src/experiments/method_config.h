// What the shaping methods (everything but `sac`) add to a run's configuration: the training
// camera and frame size of MethodHook, next to the components' own config structs, which
// RunConfig lists as sections of their own (image_encoder, text_encoder, feedback, shaping).
#pragma once

#include <string>

namespace lagea::experiments {

struct MethodHookConfig {
  std::string camera = "corner2";  // the LaGEA training camera (reference)
  int frame_size = 64;             // rendered side in px; the default encoder resizes to 16 anyway
  int vlm_frame_size = 256;        // side of the frames a VLM backend is sent (reference)
  double drain_timeout_s = 120.0;  // longest wait for a pending reflection
  int feedback_lag = 1;            // episodes between an episode's end and its feedback's use
  bool overlap_heads = true;       // train the heads on a second thread while SAC updates

  template <class V>
  void visit(V& v) {
    v("camera", camera, "training camera of frames and goal image (reference: corner2)");
    v("frame_size", frame_size, "rendered frame side in px; 64 is cheap and >= the encoder input");
    v("vlm_frame_size", vlm_frame_size, "side of frames sent to a VLM backend (reference: 256)");
    v("drain_timeout_s", drain_timeout_s,
      "longest wait for a reflection, before a checkpoint or when its rows are due");
    v("feedback_lag", feedback_lag,
      "an episode's reflection enters its rows when the episode this many later ends (waiting "
      "for a late VLM): a fixed point keeps runs reproducible; 1 leaves the VLM an episode");
    v("overlap_heads", overlap_heads,
      "train the projection heads on a second thread while SAC updates: the same numbers, on "
      "the core the simulator leaves idle during updates");
  }
};

}  // namespace lagea::experiments
