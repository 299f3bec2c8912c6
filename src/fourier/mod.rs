//! Fourier map algebra of phase curves and the ReSpect pipeline.
