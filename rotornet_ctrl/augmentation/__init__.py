"""Gyro + hub-tilt actuator stability augmentation (CR-247 Section IX, Figs 38-39)."""
