# Sensor models (docs/model.md "Parameters"). Fields of hydro_env.SensorParams.
noise: true              # -    false gives ideal sensors (no noise, no offsets, no quantization)
pos_resolution: 1.0e-6   # m    position-sensor resolution, assumed (paper gives none)
pos_noise_std: 0.5e-6    # m    position white noise, assumed
pressure_offset: 2.0e5   # Pa   half-width of the per-episode uniform offset; the paper's "accuracy of 2e5 Pa"
                         #      read as a static error bound (docs/model.md "Parameters")
pressure_noise_std: 2.0e4  # Pa white noise, assumed (about 0.05% of the 40 MPa HM20-1X400 range)
# Signal conditioning (ours; the paper differentiates the position signal and says no more).
# Cut-offs chosen together with the EDOBC gains (configs/edobc.yaml, hydro_env.tools.tune_edobc).
velocity_cutoff: 340.0   # Hz   2nd-order Butterworth low-pass after the backward difference of position
pressure_cutoff: 90.0    # Hz   1st-order low-pass on the drive-chamber pressures used by EDOBC
force_cutoff: 19.0       # Hz   1st-order low-pass on the measured load force
force_rate_cutoff: 10.0  # Hz   1st-order low-pass on the difference of the measured load force (|dF_L/dt|)
