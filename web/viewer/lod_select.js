// The LOD switching rule of the paper's viewer (§7.2), as pure functions with no three.js, so node
// can test them (tests/web/lod_select_test.mjs).
//
// A length ε at depth z spans ε·H / (2·z·tan(θ/2)) pixels on a viewport H pixels high with
// vertical field of view θ (small angle, on the view axis: the same model as docs/lod.md). No point
// of a part is nearer than z = d − r, d the distance from the eye to its bounding sphere's centre
// and r the radius, so a level whose guaranteed bound is ε is off by at most that many pixels
// anywhere on the part. The rule: draw the *coarsest* level whose bound projects to ≤ P pixels.

// Pixels spanned by a length `bound` at the nearest point of the sphere; Infinity when the eye
// is inside the bounding sphere (there, only the input is safe).
export function projectedPixels(bound, distance, radius, heightPixels, fovDegrees) {
  const depth = distance - radius;
  if (!(depth > 0)) return Infinity;
  const tanHalf = Math.tan((fovDegrees * Math.PI) / 360);
  return (bound * heightPixels) / (2 * depth * tanHalf);
}

// The largest bound allowed at this distance: the level chosen is the coarsest with bound ≤ this.
export function allowedBound(view) {
  const depth = view.distance - view.radius;
  if (!(depth > 0)) return 0;
  return (view.pixels * 2 * depth * Math.tan((view.fovDegrees * Math.PI) / 360)) / view.heightPixels;
}

// levels: [{bound, triangles}, …] in file order (level 0 = the input). view: {distance, radius,
// heightPixels, fovDegrees, pixels}. Returns the index of the level with the fewest triangles whose
// bound projects to ≤ `pixels`; 0 (the input, always exact) when none does. The comparison is done
// without division (bound·H ≤ P·2·(d−r)·tan(θ/2)) so that it is monotone in d and P.
export function selectLevel(levels, view) {
  const depth = view.distance - view.radius;
  let best = 0;
  if (!(depth > 0) || !(view.pixels > 0)) return best;
  const budget = view.pixels * 2 * depth * Math.tan((view.fovDegrees * Math.PI) / 360);
  for (let i = 1; i < levels.length; ++i) {
    const fits = levels[i].bound * view.heightPixels <= budget;
    if (fits && levels[i].triangles < levels[best].triangles) best = i;
  }
  return best;
}

// An upper bound of how far a node's matrix (three.js Matrix4.elements: column-major 4x4, affine)
// stretches a length, for the bounding sphere's radius: the square root of the largest absolute
// row sum of MᵀM, M the linear 3x3 part. Any induced norm bounds the spectral radius, so this is
// at least M's largest singular value; it equals it when the columns are orthogonal (rotations
// with per-axis scales). three.js's getMaxScaleOnAxis (the longest column) is exact there too, but
// under a shear it is below the singular value, and a sphere shrunk that way lets a level that is
// too coarse be drawn. The factor covers the rounding of the nine dot products.
export function matrixStretch(e) {
  const c = [0, 1, 2].map((j) => [e[4 * j], e[4 * j + 1], e[4 * j + 2]]);
  let worst = 0;
  for (let i = 0; i < 3; ++i) {
    let sum = 0;
    for (let j = 0; j < 3; ++j) sum += Math.abs(c[i][0] * c[j][0] + c[i][1] * c[j][1] + c[i][2] * c[j][2]);
    worst = Math.max(worst, sum);
  }
  return Math.sqrt(worst) * (1 + 1e-12);
}
