#pragma once

// Offline code builds on the real-time library (gaitdds::core). Inside
// gaitdds::offline its namespaces go by the short names they have inside
// gaitdds::core, so that `model::Model` or `signal::FeatureConfig` mean the
// same on both sides of the line.
namespace gaitdds::core {
namespace io {}
namespace model {}
namespace nn {}
namespace online {}
namespace paper {}
namespace signal {}
namespace util {}
}  // namespace gaitdds::core

namespace gaitdds::offline {
namespace io = core::io;
namespace model = core::model;
namespace nn = core::nn;
namespace online = core::online;
namespace paper = core::paper;
namespace signal = core::signal;
namespace util = core::util;
}  // namespace gaitdds::offline
