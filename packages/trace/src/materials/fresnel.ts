/**
 * Fresnel reflectance of a smooth dielectric boundary (book §6.x, Cook–Torrance's Fresnel term, in
 * its exact unpolarised form): `eta` is η_transmitted/η_incident, `cosI` the cosine on the incident
 * side (> 0). Returns 1 for total internal reflection. At normal incidence and η = 1.5: 0.04.
 */
export function fresnelDielectric(cosI: number, eta: number): number {
  const sin2T = (1 - cosI * cosI) / (eta * eta);
  if (sin2T >= 1) return 1;
  const cosT = Math.sqrt(1 - sin2T);
  const rs = (cosI - eta * cosT) / (cosI + eta * cosT);
  const rp = (eta * cosI - cosT) / (eta * cosI + cosT);
  return 0.5 * (rs * rs + rp * rp);
}

/** Schlick's approximation for a conductor given its reflectance at normal incidence (one channel). */
export function fresnelSchlick(cosI: number, f0: number): number {
  const m = 1 - Math.max(0, Math.min(1, cosI));
  const m2 = m * m;
  return f0 + (1 - f0) * m2 * m2 * m;
}
