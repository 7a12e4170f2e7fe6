"""Dataset export and the cutting-plane model: crops, training set, PointNet, train/evaluate/predict.

Modules: ``crop`` (the one CropSpec, crop centre, sphere crop, centring, sampling), ``trainset``
(the training-set file: read, atomic write, subset), ``data`` (the set in memory, load-time
augmentation), ``export`` (store -> training set), ``network`` (PointNet regressor), ``train``,
``evaluate``, ``infer`` (fused fast inference, ONNX), ``predict`` (store predictions + tool
poses), ``study`` (training-set size study). Import torch lazily.
"""
