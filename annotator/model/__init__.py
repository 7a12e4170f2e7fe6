"""Dataset export and the cutting-plane model: crops, training set, PointNet, train/evaluate/predict.

Modules: ``crop`` (sphere crop, centring, sampling), ``data`` (training-set file, load-time
augmentation), ``export`` (store -> training set), ``network`` (PointNet regressor),
``train``, ``evaluate``, ``infer`` (fused fast inference, ONNX), ``predict`` (store
predictions + tool poses), ``study`` (training-set size study). Import torch lazily.
"""
