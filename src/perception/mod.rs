//! What the driver perceives: vestibular organs, the CNS observer and the VOR.

pub mod vestibular;
