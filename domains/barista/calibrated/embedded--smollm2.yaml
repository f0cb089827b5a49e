# Fitted by `bt-action calibrate --domain barista --model embedded/smollm2 --epsilon 0.15`; do not edit by hand.
model: embedded/smollm2
domain: barista
epsilon: 0.15
date: '2026-12-20'
data_hash: 5ba9158c2af16631
nodes:
  user_agrees:
    threshold: 0.466927
    n: 6
    auc: 1.0
    auc_ci:
    - 1.0
    - 1.0
    informative: true
    prompt_hash: a58fbb01ebb6bfa5
    accuracy_at_half: 1.0
    accuracy_calibrated: 1.0
  ambiguity:
    threshold: 0.153281
    n: 44
    auc: 0.3191
    auc_ci:
    - 0.1902
    - 0.471
    informative: false
    prompt_hash: 35933f2e33da74a6
    accuracy_at_half: 0.875
    accuracy_calibrated: 0.125
  known_task:
    threshold: 0.594939
    n: 44
    auc: 0.529
    auc_ci:
    - 0.3827
    - 0.6684
    informative: false
    prompt_hash: f1f66a68784d6edd
    accuracy_at_half: 0.3438
    accuracy_calibrated: 0.5
  mapping:
    threshold: 0.556388
    n: 23
    auc: 0.5011
    auc_ci:
    - 0.3356
    - 0.6825
    informative: false
    prompt_hash: 46348cace923f119
    accuracy_at_half: 0.4737
    accuracy_calibrated: 0.4737
  feasibility:
    threshold: 0.237433
    n: 31
    auc: 0.6612
    auc_ci:
    - 0.4927
    - 0.815
    informative: false
    prompt_hash: 49dbce346fd1f634
    accuracy_at_half: 0.2083
    accuracy_calibrated: 0.4167
  physical_request:
    threshold: 0.285666
    n: 39
    auc: 0.7164
    auc_ci:
    - 0.5311
    - 0.8836
    informative: true
    prompt_hash: 4f9bd0a30895c9a0
    accuracy_at_half: 0.1875
    accuracy_calibrated: 0.75
  capability:
    threshold: 0.747711
    n: 31
    auc: 0.5426
    auc_ci:
    - 0.367
    - 0.7207
    informative: false
    prompt_hash: 24668c49f7c6d5f4
    accuracy_at_half: 0.875
    accuracy_calibrated: 0.5
  needs_new_plan:
    threshold: 0.603239
    n: 23
    auc: 0.4218
    auc_ci:
    - 0.2585
    - 0.6077
    informative: false
    prompt_hash: 0f219e59ba315632
    accuracy_at_half: 0.4737
    accuracy_calibrated: 0.5263
knowno:
  task_options:
    qhat: 0.9559
    n: 33
    prompt_hash: 67a1af1498c4a2b5
    permutations: 3
    coverage: 0.8571
    set_size: 9.6429
    help_rate: 1.0
objective: balanced_accuracy
texts: {}
