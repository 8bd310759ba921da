# The classifier's search space for models/tune-hugadb.sh classifier: every
# field of gait-tune's built-in space, the ranges narrowed where a trial would
# otherwise train for more than ~15 min per fold on one core.
window_length_samples: {low: 30, high: 120}
hidden_layers: {low: 1, high: 3}
hidden_units: {low: 32, high: 256, log: true}
hidden_activation: {choices: [relu, tanh]}
learning_rate: {low: 0.0003, high: 0.01, log: true}
batch_size: {low: 512, high: 8192, log: true}
dropout_rate: {low: 0.0, high: 0.3}
weight_decay: {low: 0.00001, high: 0.1, log: true}
max_epochs: {low: 2, high: 12, log: true}
