"""The paper's experiments in one room: its two scenarios and tables (`reproduce`) and the
speed / rotation-rate sweeps of its Figures 19 and 23 (`sensitivity`)."""
