#pragma once

#include "gaitdds/core/nn/architecture.hpp"
#include "gaitdds/core/nn/mlp.hpp"
#include "gaitdds/core/nn/random.hpp"
#include "gaitdds/core/nn/training_options.hpp"
#include "gaitdds/offline/realtime_names.hpp"

// The trainer works on the real-time library's networks and options.
namespace gaitdds::offline::training {
using nn::Activation;
using nn::AdamOptions;
using nn::Architecture;
using nn::DenseLayer;
using nn::ForwardBuffers;
using nn::LossKind;
using nn::MatrixX;
using nn::Mlp;
using nn::Rng;
using nn::TrainingOptions;
using nn::VectorX;
}  // namespace gaitdds::offline::training
