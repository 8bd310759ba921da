# The gait-train configuration both HuGaDB scripts write (models/train-hugadb-models.sh,
# models/finetune-sim-models.sh): the paper's settings, each subject's level
# walking per leg normalising its recordings (normalization: device; 50
# samples of margin, since HuGaDB's level walking between flights lasts 3-4 s),
# the classifiers seeing the modes balanced (stairs are a fifth of the
# walking), one thread so the model files are the same bit for bit each run.
#   hugadb_train_config ROLE MODEL_ID TRAIN_LIST VALIDATION_LIST [INITIAL_MODEL] > ROLE.yaml
hugadb_train_config() {
  local role=$1 model_id=$2 train=$3 validation=$4 initial=${5:-}
  echo "model: $role"
  echo "model_id: $model_id"
  [[ -z $initial ]] || echo "initial_model: $initial"
  cat <<YAML
output: $role.model
train: [$train]
validation: [$validation]
normalization: device
$([[ $role == estimator ]] || echo "balance_modes: true")
normalization_margin_samples: 50
seed: 1
threads: 1
YAML
}

# The same settings for gait-crossval, which chooses the data per fold:
#   hugadb_crossval_config ROLE MODEL_ID > ROLE.yaml
hugadb_crossval_config() {
  local role=$1 model_id=$2
  echo "model: $role"
  echo "model_id: $model_id"
  cat <<YAML
normalization: device
$([[ $role == estimator ]] || echo "balance_modes: true")
normalization_margin_samples: 50
seed: 1
YAML
}
