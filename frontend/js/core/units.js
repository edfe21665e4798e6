// Constants and conversions the dashboard needs to show a value in another unit while the user
// types (a speed as Fn, kn or m/s; a wave frequency as omega or lambda/L). Nothing here computes a
// result: the API does that, and returns every number it shows.

export const G = 9.80665; // m/s^2, standard gravity (as the backend's physics.constants)
export const KNOT = 1852 / 3600; // m/s per knot

/** Froude number on a length L [m] to m/s and back: Fn = V / sqrt(g L). */
export const fnToMps = (fn, L) => fn * Math.sqrt(G * L);
export const mpsToFn = (v, L) => v / Math.sqrt(G * L);

/** The frequency scale sqrt(g / L) [rad/s] of a hull of length L: omega sqrt(L/g) is the
 * non-dimensional frequency the RAO defaults are set in. */
export const lengthFrequency = (L) => Math.sqrt(G / L);

/** Froude scaling of a time from a reference length to L: times scale as sqrt(L / L_ref)
 * (a default duration set for one ship, carried to another). */
export const froudeTimeScale = (L, Lref) => Math.sqrt(L / Lref);

/** Deep-water regular wave: length [m] of a frequency [rad/s], lambda = 2 pi g / omega^2, and back
 * (a unit change between the two ways the forms let a frequency be typed). */
export const waveLength = (omega) => (2 * Math.PI * G) / (omega * omega);
export const waveOmega = (lambda) => Math.sqrt((2 * Math.PI * G) / lambda);

/** The wave period [s] whose deep-water length is lambda [m] (a peak period Tp for a peak length). */
export const wavePeriod = (lambda) => Math.sqrt((2 * Math.PI * lambda) / G);
