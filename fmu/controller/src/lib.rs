//! controller FMU adapter
