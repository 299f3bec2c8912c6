//! Disk integration of a longitudinally varying planet.
