// Pure edits of a Map JSON (operator/API.md): each returns a new map and leaves its argument
// untouched, so the editor's History can hold every version. Only shape is checked here; what
// the car can drive is the C++ validation's call (POST /api/maps/preview).

export function emptyMap(name = 'untitled') {
  return { name, closed: true, datum: null, waypoints: [], fence_posts: [], detected_posts: [] };
}

function finite(v, what) {
  if (typeof v !== 'number' || !Number.isFinite(v)) {
    throw new TypeError(`${what} must be a finite number, got ${JSON.stringify(v)}`);
  }
  return v;
}

function point(p, what) {
  return { east_m: finite(p.east_m, `${what}.east_m`), north_m: finite(p.north_m, `${what}.north_m`) };
}

function index(list, i, what) {
  if (!Number.isInteger(i) || i < 0 || i >= list.length) {
    throw new RangeError(`${what} index ${i} is out of range (0..${list.length - 1})`);
  }
  return i;
}

/** Takes a map as the server sent it and fills what a legacy map may lack. */
export function normalizeMap(m) {
  if (typeof m !== 'object' || m === null) throw new TypeError('map must be an object');
  if (typeof m.name !== 'string' || m.name === '') throw new TypeError('map.name must be a non-empty string');
  if (!Array.isArray(m.waypoints)) throw new TypeError('map.waypoints must be an array');
  return {
    name: m.name,
    closed: Boolean(m.closed),
    datum: m.datum ?? null,
    waypoints: m.waypoints.map((w, i) => ({
      ...point(w, `waypoints[${i}]`),
      speed_limit_mps: finite(w.speed_limit_mps ?? 0, `waypoints[${i}].speed_limit_mps`),
      // The road edges (0 = unknown): kept through every edit, so a save recomputes the line.
      left_edge_m: finite(w.left_edge_m ?? 0, `waypoints[${i}].left_edge_m`),
      right_edge_m: finite(w.right_edge_m ?? 0, `waypoints[${i}].right_edge_m`),
    })),
    fence_posts: (m.fence_posts ?? []).map((p, i) => point(p, `fence_posts[${i}]`)),
    detected_posts: (m.detected_posts ?? []).map((p, i) => point(p, `detected_posts[${i}]`)),
  };
}

/**
 * Inserts a waypoint before `at` (default: the end); a new one takes its neighbour's limit and
 * road edges (it lies on the same road).
 */
export function addWaypoint(map, p, at = map.waypoints.length) {
  if (!Number.isInteger(at) || at < 0 || at > map.waypoints.length) {
    throw new RangeError(`waypoint insertion index ${at} is out of range (0..${map.waypoints.length})`);
  }
  const neighbour = map.waypoints[Math.max(0, at - 1)];
  const w = {
    ...point(p, 'waypoint'),
    speed_limit_mps: neighbour ? neighbour.speed_limit_mps : 0,
    left_edge_m: neighbour?.left_edge_m ?? 0,
    right_edge_m: neighbour?.right_edge_m ?? 0,
  };
  const waypoints = map.waypoints.slice();
  waypoints.splice(at, 0, w);
  return { ...map, waypoints };
}

export function moveWaypoint(map, i, p) {
  index(map.waypoints, i, 'waypoint');
  const waypoints = map.waypoints.slice();
  waypoints[i] = { ...waypoints[i], ...point(p, 'waypoint') };
  return { ...map, waypoints };
}

export function deleteWaypoint(map, i) {
  index(map.waypoints, i, 'waypoint');
  return { ...map, waypoints: map.waypoints.filter((_, k) => k !== i) };
}

/** 0 means "no limit of its own" (the controller's profile decides), as in the .wyp format. */
export function setSpeedLimit(map, i, speed_limit_mps) {
  index(map.waypoints, i, 'waypoint');
  finite(speed_limit_mps, 'speed_limit_mps');
  if (speed_limit_mps < 0) throw new RangeError(`speed_limit_mps must be >= 0, got ${speed_limit_mps}`);
  const waypoints = map.waypoints.slice();
  waypoints[i] = { ...waypoints[i], speed_limit_mps };
  return { ...map, waypoints };
}

export function addFencePost(map, p) {
  return { ...map, fence_posts: [...map.fence_posts, point(p, 'fence post')] };
}

export function moveFencePost(map, i, p) {
  index(map.fence_posts, i, 'fence post');
  const fence_posts = map.fence_posts.slice();
  fence_posts[i] = point(p, 'fence post');
  return { ...map, fence_posts };
}

export function deleteFencePost(map, i) {
  index(map.fence_posts, i, 'fence post');
  return { ...map, fence_posts: map.fence_posts.filter((_, k) => k !== i) };
}

export function setClosed(map, closed) {
  return { ...map, closed: Boolean(closed) };
}

export function rename(map, name) {
  // The store's own rule (fsae-operator's valid_map_name): a file name with no path in it.
  if (!/^[A-Za-z0-9_-]{1,64}$/.test(name)) {
    throw new RangeError(`map name '${name}': use 1-64 letters, digits, '_' or '-'`);
  }
  return { ...map, name };
}
