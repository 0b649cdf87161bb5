// The image backends behind make_image_encoder (internal to the encoders layer).
#pragma once

#include <memory>
#include <string>

#include "encoders/image_encoder.h"

namespace lagea::encoders {

std::unique_ptr<ImageEncoder> make_pixels_encoder(const PixelsConfig& config, int batch);
std::unique_ptr<ImageEncoder> make_randconv_encoder(const RandConvConfig& config, int batch);
std::unique_ptr<ImageEncoder> make_histogram_encoder(const HistogramConfig& config, int batch);
std::unique_ptr<ImageEncoder> make_torchscript_image_encoder(const std::string& path,
                                                             const TorchScriptImageConfig& config,
                                                             int batch);
std::unique_ptr<ImageEncoder> make_fitted_image_encoder(const std::string& path, int batch);

}  // namespace lagea::encoders
