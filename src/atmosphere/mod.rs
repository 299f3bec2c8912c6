//! Temperature profiles: Guillot (2010) in the Line et al. (2013) form,
//! Madhusudhan & Seager (2009), isothermal.
