# How models/press_bell_reward.safetensors was trained (ohprl reward-classifier train LABELS
# --settings models/press_bell_reward_training.yaml --out MODEL); every key is optional and
# checked strictly (ohprl's defaults shown).
hidden: [64, 64]      # MLP widths
steps: 3000           # Adam steps on balanced batches
batch: 256            # half successes, half failures
learning_rate: 1.0e-3
validation: 0.15      # share of episodes that picks the threshold
holdout: 0.2          # share held out and only measured
min_precision: 0.99   # the threshold is the lowest reaching this on validation
seed: 0
