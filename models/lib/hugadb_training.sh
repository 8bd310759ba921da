# The gait-train configuration the HuGaDB scripts write (models/train-hugadb-models.sh,
# models/finetune-sim-models.sh, models/crossval-hugadb.sh): the paper's
# settings, each subject's level walking per leg normalising its recordings
# (normalization: device; 50 samples of margin, since HuGaDB's level walking
# between flights lasts 3-4 s), the classifiers seeing the modes balanced
# (stairs are a fifth of the walking), one thread so the model files are the
# same bit for bit each run.
#
# The real-data models train a fixed number of epochs on every subject they
# are given, with no subject held back for early stopping. With the paper's
# networks (SETTINGS paper), the median over the eight folds of the epoch
# early stopping kept (gait-crossval with one validation subject per fold,
# "Epoch kept" in its report: 7, 3.5, 10); the searched networks below train
# for the epochs their search chose (estimator 5, classifier 4).
hugadb_epochs() {  # ROLE [SETTINGS=shipped|paper]
  case $1 in
    estimator) [[ ${2:-shipped} == shipped ]] && echo 5 || echo 7 ;;
    classifier) echo 4 ;;
    baseline) echo 10 ;;
  esac
}

# The estimator's and the classifier's networks and training settings that
# hyper-parameter searches bounded to 150 000 weights found, each better than
# the paper's over three seeds: the classifier's searched for
# balanced accuracy (models/tune-hugadb.sh classifier ... 150000: trial 1 of
# models/hugadb/tune-classifier-max-150000.txt), the estimator's for the
# slope's sign with its phase MAE bounded to 0.1 point above the paper's
# network's (models/tune-hugadb.sh estimator ... 14 150000 0.1: trial 11 of
# models/hugadb/tune-estimator-max-150000-phase-0.1.txt). The baseline keeps
# the paper's. SETTINGS paper leaves the paper's networks (the searches start
# from them).
hugadb_network_settings() {  # ROLE [SETTINGS=shipped|paper]
  [[ ${2:-shipped} == shipped ]] || return 0
  case $1 in
    estimator)
      cat <<YAML
window_length_samples: 57
hidden_layers: 2
hidden_units: 238
hidden_activation: tanh
learning_rate: 0.000443
batch_size: 790
dropout_rate: 0.1283
weight_decay: 0.0008939
YAML
      ;;
    classifier)
      cat <<YAML
window_length_samples: 105
hidden_layers: 1
hidden_units: 92
hidden_activation: tanh
learning_rate: 0.001906
batch_size: 1017
dropout_rate: 0.1993
weight_decay: 0.007604
YAML
      ;;
  esac
}

# The shipped estimator and classifier also learn each training device at
# another cadence: one copy of it stretched in time by a factor drawn in
# 0.85-1.15 (models/hugadb/robustness.txt against
# crossval-augmentation-none.txt: as accurate, and phase MAE 1.40 % instead of
# 2.83 % on walks 15 % faster, for +0.11 points at the recorded cadence). The
# baseline and the searches' paper settings (SETTINGS paper) train on the
# recordings alone.
hugadb_augmentation() {  # ROLE [SETTINGS=shipped|paper]
  [[ $1 != baseline && ${2:-shipped} == shipped ]] || return 0
  echo "augmentation: {copies: 1, time_stretch_percent: 15}"
}

hugadb_common_settings() {  # ROLE [SEED=1]
  cat <<YAML
normalization: device
$([[ $1 == estimator ]] || echo "balance_modes: true")
normalization_margin_samples: 50
seed: ${2:-1}
YAML
}

# With a validation list, early stopping on it (fine-tuning on a short walk);
# without, the fixed number of epochs above.
#   hugadb_train_config ROLE MODEL_ID TRAIN_LIST VALIDATION_LIST [INITIAL_MODEL] > ROLE.yaml
hugadb_train_config() {
  local role=$1 model_id=$2 train=$3 validation=$4 initial=${5:-}
  echo "model: $role"
  echo "model_id: $model_id"
  [[ -z $initial ]] || echo "initial_model: $initial"
  echo "output: $role.model"
  echo "train: [$train]"
  if [[ -n $validation ]]; then
    echo "validation: [$validation]"
  else
    echo "patience: 0"
    echo "max_epochs: $(hugadb_epochs "$role")"
  fi
  if [[ -z $initial ]]; then  # fine-tuning keeps the initial model's network and trains on the walk as recorded
    hugadb_network_settings "$role"
    hugadb_augmentation "$role"
  fi
  hugadb_common_settings "$role"
  echo "threads: 1"
}

# The same settings for gait-crossval, which chooses the data per fold; with
# "fixed", the fixed number of epochs (for --validation-subjects 0); with
# "paper", the paper's classifier network instead of the searched one, and
# no augmentation:
#   hugadb_crossval_config ROLE MODEL_ID [fixed] [SEED] [shipped|paper] > ROLE.yaml
hugadb_crossval_config() {
  local role=$1 model_id=$2 epochs=${3:-} seed=${4:-1} settings=${5:-shipped}
  echo "model: $role"
  echo "model_id: $model_id"
  if [[ $epochs == fixed ]]; then
    echo "patience: 0"
    echo "max_epochs: $(hugadb_epochs "$role" "$settings")"
  fi
  hugadb_network_settings "$role" "$settings"
  hugadb_augmentation "$role" "$settings"
  hugadb_common_settings "$role" "$seed"
}

# The test conditions under which cross-validated fold models are scored
# again (gait-crossval --keep-existing-models): other mountings, a slower
# sensor, other cadences.
HUGADB_ROBUSTNESS_CONDITIONS=("--test-rotation anterior:10" "--test-rotation proximal:10" "--test-rotation right:10"
  "--test-source-rate-hz 40" "--test-rotation anterior:20" "--test-rotation proximal:20"
  "--test-time-stretch 0.85" "--test-time-stretch 1.15")

# The recordings a cross-validation runs on: every HuGaDB file with walking,
# imported into WORK/recordings (the importer's report in WORK/import.txt);
# exit 2 naming the folder when HuGaDB is not there.
#   hugadb_crossval_import SCRIPT_NAME HUGADB_DIR TOOLS_DIR WORK_DIR
hugadb_crossval_import() {
  local script=$1 hugadb=$2 tools=$3 work=$4
  if [[ ! -d "$hugadb/Data" ]]; then
    echo "$script: $hugadb/Data not found (HuGaDB is not part of the repository)" >&2
    exit 2
  fi
  mkdir -p "$work"
  "$tools/gait-import/gait-import" --hugadb "$hugadb" --out "$work/recordings" --min-level-walking-s 0 \
    > "$work/import.txt"
}
