//! Rust identifiers from the description's names: the one spelling every generated module uses
//! (`generate.rs`, `names.rs`).

/// `vehicle.angularVelocity.x` → `VEHICLE_ANGULAR_VELOCITY_X`; `cnsBased` → `CNS_BASED`.
pub fn const_name(name: &str) -> String {
    let mut out = String::new();
    let mut prev_lower = false;
    for c in name.chars() {
        if c == '.' {
            out.push('_');
            prev_lower = false;
        } else if c.is_ascii_uppercase() {
            if prev_lower {
                out.push('_');
            }
            out.push(c);
            prev_lower = false;
        } else {
            out.push(c.to_ascii_uppercase());
            prev_lower = c.is_ascii_lowercase() || c.is_ascii_digit();
        }
    }
    out
}

/// `AccelerationKind` → `acceleration_kind`.
pub fn module_name(type_name: &str) -> String {
    const_name(type_name).to_ascii_lowercase()
}
