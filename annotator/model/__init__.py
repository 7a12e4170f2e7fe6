"""Dataset export and the cutting-plane model: crops, training set, PointNet, train/evaluate/predict.

Modules: ``crop`` (the one CropSpec, crop centre, sphere crop, centring, sampling; it imports
no other module of this package), ``trainset`` (the training-set file: read, atomic write,
subset), ``data`` (the set in memory, load-time augmentation), ``export`` (store -> training
set), ``netconfig`` (the network's shape, torch-free), ``network`` (PointNet regressor),
``train`` (TrainConfig, checkpoints, a set's or run's crop spec), ``evaluate``, ``infer`` (fused
fast inference), ``onnx_net`` (the fused network in ONNX), ``predict`` (store predictions + tool
poses), ``study`` (training-set size study); the ``detect_*`` modules and ``detector``: the ear detector. Figures are drawn by
:mod:`annotator.figures`. Import torch lazily.
"""
