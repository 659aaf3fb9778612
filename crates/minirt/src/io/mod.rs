//! Encoding rendered films to files: PNG, binary PPM (P6) and OpenEXR.
