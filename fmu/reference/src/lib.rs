//! reference FMU adapter
