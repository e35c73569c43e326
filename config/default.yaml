# bodyfollow configuration, written by `bodyfollow config show`.
# Every key is required; each is described above it and in docs/configuration.md.
# Check a file with `bodyfollow config check FILE`.

# Robot model and control loop.
robot:
  # Robot model (URDF) file, relative to the data folder ($BODYFOLLOW_DATA_DIR if set, else the
  # source tree).
  # text, not empty
  urdf: "models/tiago_dual_omni/tiago_dual_omni.urdf"

  # Rate of the control loop: how often operator input is turned into robot commands.
  # integer, Hz, 10 .. 1000
  control_rate: 100
