// The page of a holes3d detect result (view.html): the data is the JSON in #holes3d-data, the
// libraries (three.js r111 with OrbitControls and the fat lines) are inlined before this script.
// window.holes3dView tells a test what was drawn, and lets it select a loop.
(function () {
  'use strict';

  const view = { ready: false, error: null, selected: -1 };
  window.holes3dView = view;
  const $ = (id) => document.getElementById(id);

  function fail(message) {
    view.error = message;
    const box = $('message');
    box.textContent = message;
    box.hidden = false;
    console.error('holes3d view: ' + message);
  }

  // Little-endian uint16 triples (base64) to local float coordinates.
  function decodePositions(base64, quantisation) {
    const text = atob(base64);
    const bytes = new Uint8Array(text.length);
    for (let i = 0; i < text.length; ++i) bytes[i] = text.charCodeAt(i);
    const words = new DataView(bytes.buffer);
    const count = bytes.length / 2;
    const positions = new Float32Array(count);
    const origin = quantisation.origin, step = quantisation.step;
    for (let i = 0; i < count; ++i) {
      const axis = i % 3;
      positions[i] = origin[axis] + words.getUint16(2 * i, true) * step[axis];
    }
    return positions;
  }

  function formatNumber(value) {
    if (value === null || value === undefined || !isFinite(value)) return '\u2013';
    if (value === 0) return '0';
    const magnitude = Math.abs(value);
    if (magnitude >= 1e5 || magnitude < 1e-3) return value.toExponential(2);
    return String(Number(value.toPrecision(4)));
  }

  function formatCount(value) {
    return Number(value).toLocaleString('en-US');
  }

  // Round points of a size in the cloud's units, never below `minPixels`, fading towards the
  // background with depth (so that the front of the cloud reads in front of its back).
  function pointMaterial(colour, size, minPixels, background) {
    return new THREE.ShaderMaterial({
      uniforms: {
        colour: { value: new THREE.Color(colour) },
        background: { value: new THREE.Color(background) },
        size: { value: size },
        scale: { value: 1 },
        minPixels: { value: minPixels },
        fadeNear: { value: 0 },
        fadeFar: { value: 1 },
      },
      vertexShader: [
        'uniform float size, scale, minPixels, fadeNear, fadeFar;',
        'varying float fade;',
        'void main() {',
        '  vec4 eye = modelViewMatrix * vec4(position, 1.0);',
        '  gl_PointSize = max(minPixels, size * scale / -eye.z);',
        '  fade = clamp((-eye.z - fadeNear) / max(fadeFar - fadeNear, 1e-9), 0.0, 1.0);',
        '  gl_Position = projectionMatrix * eye;',
        '}',
      ].join('\n'),
      fragmentShader: [
        'uniform vec3 colour, background;',
        'varying float fade;',
        'void main() {',
        '  vec2 c = gl_PointCoord - 0.5;',
        '  if (dot(c, c) > 0.25) discard;',
        '  gl_FragColor = vec4(mix(colour, background, 0.55 * fade), 1.0);',
        '}',
      ].join('\n'),
    });
  }

  function main() {
    const data = JSON.parse($('holes3d-data').textContent);
    const kinds = {};
    data.kinds.forEach((kind) => { kinds[kind.name] = kind; });
    document.title = data.title + ' - holes3d';
    $('title').textContent = data.title;

    const facts = $('facts');
    data.facts.forEach(([name, value]) => {
      const term = document.createElement('dt');
      term.textContent = name;
      const description = document.createElement('dd');
      description.textContent = value;
      facts.append(term, description);
    });
    const shownPoints = data.cloud.shown + data.boundary.shown;
    $('thinning').textContent = shownPoints < data.points
      ? 'Showing ' + formatCount(shownPoints) + ' of ' + formatCount(data.points) +
        ' points: the cloud is thinned for display (the same points on every run); all ' +
        formatCount(data.boundary.shown) + ' boundary points and all ' +
        formatCount(data.loops.length) + ' loops are shown.'
      : 'All ' + formatCount(data.points) + ' points are shown.';
    if (shownPoints >= data.points) $('thinning').style.background = 'transparent';

    const canvas = $('canvas');
    const background = getComputedStyle(document.body).getPropertyValue('--stage').trim();
    let renderer;
    try {
      renderer = new THREE.WebGLRenderer({ canvas: canvas, antialias: true });
    } catch (error) {
      fail('This browser cannot show the 3D view (WebGL is not available). The table still ' +
           'lists the loops; holes3d detect --svg draws a static picture.');
      buildTable(data, kinds, () => {});
      return;
    }
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.setClearColor(new THREE.Color(background), 1);

    const scene = new THREE.Scene();
    const q = data.quantisation;
    const lower = new THREE.Vector3().fromArray(q.origin);
    const upper = new THREE.Vector3(q.origin[0] + 65535 * q.step[0],
      q.origin[1] + 65535 * q.step[1], q.origin[2] + 65535 * q.step[2]);
    if (data.points === 0) upper.copy(lower);
    const box = new THREE.Box3(lower, upper);
    const centre = box.getCenter(new THREE.Vector3());
    const radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 1e-9);

    // Points: a world size of about the spacing, larger where the cloud is thinned.
    const spacing = data.spacing > 0 ? data.spacing : radius / 200;
    const density = data.cloud.shown > 0 ? Math.sqrt(data.cloud.candidates / data.cloud.shown) : 1;
    const layers = {};
    function addPoints(name, base64, colour, size, minPixels) {
      const geometry = new THREE.BufferGeometry();
      geometry.setAttribute('position',
        new THREE.BufferAttribute(decodePositions(base64, q), 3));
      const points = new THREE.Points(geometry, pointMaterial(colour, size, minPixels, background));
      points.frustumCulled = false;
      scene.add(points);
      layers[name] = [points];
      return points;
    }
    const pointObjects = [
      addPoints('cloud', data.cloud.positions, data.colours.cloud, 0.75 * spacing * density, 2),
      addPoints('boundary', data.boundary.positions, data.colours.boundary, 0.95 * spacing, 2.5),
    ];

    // Loops: a white halo under a line in the kind's colour, drawn over the points (never
    // hidden by the surface in front of them: the loops are what the page is for).
    const loopPositions = decodePositions(data.loop_positions, q);
    const loops = [];
    let first = 0;
    data.loops.forEach((loop, index) => {
      const count = loop.points;
      const vertices = loopPositions.subarray(3 * first, 3 * (first + count));
      first += count;
      // Back to the first vertex, unless the border is open.
      const positions = new Float32Array(3 * count + (loop.open ? 0 : 3));
      positions.set(vertices);
      if (!loop.open)
        positions.set(vertices.subarray(0, 3), 3 * count);
      const geometry = new THREE.LineGeometry();
      geometry.setPositions(positions);
      const make = (colour, width, order) => {
        const material = new THREE.LineMaterial({
          color: new THREE.Color(colour).getHex(), linewidth: width, depthTest: false,
          depthWrite: false, transparent: true,
        });
        const line = new THREE.Line2(geometry, material);
        line.computeLineDistances();
        line.renderOrder = order;
        line.frustumCulled = false;
        scene.add(line);
        return line;
      };
      const halo = make('#ffffff', 6, 10 + 2 * index);
      const line = make(kinds[loop.kind].colour, 3.5, 11 + 2 * index);
      const bounds = new THREE.Box3().setFromArray(vertices);
      loops.push({ index: index, data: loop, vertices: vertices, halo: halo, line: line,
                   centre: bounds.getCenter(new THREE.Vector3()),
                   radius: Math.max(bounds.getSize(new THREE.Vector3()).length() / 2, spacing) });
      (layers[loop.kind] = layers[loop.kind] || []).push(halo, line);
    });

    const camera = new THREE.PerspectiveCamera(35, 1, radius / 1000, radius * 100);
    const controls = new THREE.OrbitControls(camera, canvas);
    controls.enableDamping = false;
    controls.screenSpacePanning = true;
    controls.maxDistance = radius * 30;
    controls.minDistance = spacing;
    // The arrow keys scroll the panel, not the view.
    controls.enableKeys = false;

    // The first view: along the smallest principal axis, as the SVG (the frame is the
    // principal one: x to the right, y up).
    function home() {
      const size = box.getSize(new THREE.Vector3());
      const tangent = Math.tan(camera.fov * Math.PI / 360);
      const fit = Math.max(size.y / 2 / tangent, size.x / 2 / (tangent * camera.aspect));
      const distance = 1.1 * fit + size.z / 2;
      camera.up.set(0, 1, 0);
      camera.position.set(centre.x, centre.y, centre.z + Math.max(distance, 2 * spacing));
      controls.target.copy(centre);
      controls.update();
    }

    function resize() {
      const width = Math.max(canvas.clientWidth, 1), height = Math.max(canvas.clientHeight, 1);
      renderer.setSize(width, height, false);
      camera.aspect = width / height;
      camera.updateProjectionMatrix();
      const buffer = renderer.getDrawingBufferSize(new THREE.Vector2());
      loops.forEach((loop) => {
        loop.halo.material.resolution.set(buffer.x, buffer.y);
        loop.line.material.resolution.set(buffer.x, buffer.y);
      });
    }

    function render() {
      const distance = camera.position.distanceTo(centre);
      const scale = renderer.getDrawingBufferSize(new THREE.Vector2()).y /
                    (2 * Math.tan(camera.fov * Math.PI / 360));
      pointObjects.forEach((points) => {
        const uniforms = points.material.uniforms;
        uniforms.scale.value = scale;
        uniforms.fadeNear.value = Math.max(distance - radius, 0);
        uniforms.fadeFar.value = distance + radius;
      });
      renderer.render(scene, camera);
    }

    function styleLoops() {
      loops.forEach((loop) => {
        const chosen = view.selected === loop.index;
        const dimmed = view.selected >= 0 && !chosen;
        loop.line.material.linewidth = chosen ? 6 : 3.5;
        loop.halo.material.linewidth = chosen ? 10 : 6;
        loop.line.material.uniforms.opacity.value = dimmed ? 0.35 : 1;
        loop.halo.material.uniforms.opacity.value = dimmed ? 0.35 : 1;
        // The chosen loop over all others.
        loop.halo.renderOrder = (chosen ? 1e6 : 10) + 2 * loop.index;
        loop.line.renderOrder = (chosen ? 1e6 : 10) + 2 * loop.index + 1;
      });
    }

    // Focus: the loop in the middle of the view, from the current direction, at the distance
    // where it spans half of the view.
    function select(index, focus) {
      view.selected = index;
      styleLoops();
      table.highlight(index);
      if (index >= 0 && focus) {
        const loop = loops[index];
        const direction = camera.position.clone().sub(controls.target).normalize();
        const tangent = Math.tan(camera.fov * Math.PI / 360);
        const distance = Math.max(2 * loop.radius / (tangent * Math.min(1, camera.aspect)),
                                  4 * spacing);
        controls.target.copy(loop.centre);
        camera.position.copy(loop.centre).addScaledVector(direction, distance);
        controls.update();
      }
      render();
    }

    // Screen positions (CSS pixels from the canvas' top left) of a loop's vertices.
    function project(index) {
      const rect = canvas.getBoundingClientRect();
      const vertices = loops[index].vertices;
      const result = [];
      const point = new THREE.Vector3();
      for (let i = 0; i < vertices.length; i += 3) {
        point.set(vertices[i], vertices[i + 1], vertices[i + 2]).project(camera);
        if (point.z < -1 || point.z > 1) continue;
        result.push([(point.x + 1) / 2 * rect.width, (1 - point.y) / 2 * rect.height]);
      }
      return result;
    }

    // The visible loop nearest to a click, within 10 pixels of one of its edges.
    function pick(x, y) {
      let best = -1, bestDistance = 10;
      loops.forEach((loop) => {
        if (!loop.line.visible) return;
        const screen = project(loop.index);
        for (let i = 0; i < screen.length; ++i) {
          const a = screen[i], b = screen[(i + 1) % screen.length];
          const dx = b[0] - a[0], dy = b[1] - a[1];
          const length2 = dx * dx + dy * dy;
          const t = length2 > 0
            ? Math.min(1, Math.max(0, ((x - a[0]) * dx + (y - a[1]) * dy) / length2)) : 0;
          const distance = Math.hypot(x - a[0] - t * dx, y - a[1] - t * dy);
          if (distance < bestDistance) { bestDistance = distance; best = loop.index; }
        }
      });
      return best;
    }

    const table = buildTable(data, kinds, (index) => select(index, true));
    buildLegend(data, kinds, layers, render);

    let down = null;
    canvas.addEventListener('pointerdown', (event) => { down = [event.clientX, event.clientY]; });
    canvas.addEventListener('pointerup', (event) => {
      if (!down || Math.hypot(event.clientX - down[0], event.clientY - down[1]) > 4) return;
      const rect = canvas.getBoundingClientRect();
      const index = pick(event.clientX - rect.left, event.clientY - rect.top);
      select(index, false);
      if (index >= 0) table.reveal(index);
    });
    function reset() {
      home();
      select(-1, false);
    }
    $('reset').addEventListener('click', reset);
    window.addEventListener('keydown', (event) => {
      if (event.target.tagName === 'INPUT') return;
      if (event.key === 'Escape') select(-1, false);
      if (event.key === 'r' || event.key === 'R') reset();
    });
    controls.addEventListener('change', render);
    window.addEventListener('resize', () => { resize(); render(); });

    resize();
    home();
    styleLoops();
    render();

    Object.assign(view, {
      ready: true,
      loops: data.loops.length,
      select: (index) => select(index, true),
      reset: reset,
      project: project,
    });
  }

  // The table of loops: click a row to focus its loop; click a header to sort.
  function buildTable(data, kinds, onSelect) {
    const body = document.querySelector('#loops tbody');
    const rows = data.loops.map((loop, index) => {
      const row = document.createElement('tr');
      row.dataset.index = index;
      const kind = kinds[loop.kind];
      const cells = [String(index + 1), null, formatNumber(loop.length), formatNumber(loop.area),
                     formatCount(loop.points)];
      cells.forEach((text, column) => {
        const cell = document.createElement('td');
        if (column === 1) {
          const type = document.createElement('span');
          type.className = 'type';
          const swatch = document.createElement('span');
          swatch.className = 'swatch';
          swatch.style.background = kind.colour;
          type.append(swatch, document.createTextNode(kind.name + (loop.open ? ' (open)' : '')));
          type.title = kind.label;
          cell.append(type);
        } else {
          cell.textContent = text;
          cell.className = 'number';
        }
        row.append(cell);
      });
      row.addEventListener('click', () => onSelect(index));
      return row;
    });
    const order = data.loops.map((loop, index) => index);
    function show() {
      body.replaceChildren(...order.map((index) => rows[index]));
    }
    if (rows.length === 0) {
      const row = document.createElement('tr');
      const cell = document.createElement('td');
      cell.colSpan = 5;
      cell.className = 'empty';
      cell.textContent = 'No loop was found.';
      row.append(cell);
      body.append(row);
    } else {
      show();
    }
    document.querySelectorAll('#loops th').forEach((header) => {
      header.addEventListener('click', () => {
        const key = header.dataset.key;
        const descending = header.getAttribute('aria-sort') === 'ascending';
        document.querySelectorAll('#loops th').forEach((h) => h.removeAttribute('aria-sort'));
        header.setAttribute('aria-sort', descending ? 'descending' : 'ascending');
        const value = (index) => key === 'index' ? index : data.loops[index][key];
        order.sort((a, b) => {
          const x = value(a), y = value(b);
          const compare = x < y ? -1 : x > y ? 1 : a - b;
          return descending ? -compare : compare;
        });
        show();
      });
    });
    return {
      highlight(index) {
        rows.forEach((row, i) => row.classList.toggle('selected', i === index));
      },
      reveal(index) {
        rows[index].scrollIntoView({ block: 'nearest' });
      },
    };
  }

  // The legend: one line per kind of loop present and per layer of points, each a switch.
  function buildLegend(data, kinds, layers, render) {
    const legend = $('legend');
    const counts = {};
    data.loops.forEach((loop) => { counts[loop.kind] = (counts[loop.kind] || 0) + 1; });
    function entry(mark, text, count, objects) {
      const item = document.createElement('li');
      const label = document.createElement('label');
      const box = document.createElement('input');
      box.type = 'checkbox';
      box.checked = true;
      box.addEventListener('change', () => {
        objects.forEach((object) => { object.visible = box.checked; });
        render();
      });
      const counter = document.createElement('span');
      counter.className = 'count';
      counter.textContent = count;
      label.append(box, mark, document.createTextNode(text), counter);
      item.append(label);
      legend.append(item);
    }
    data.kinds.forEach((kind) => {
      if (!counts[kind.name]) return;
      const swatch = document.createElement('span');
      swatch.className = 'swatch';
      swatch.style.background = kind.colour;
      entry(swatch, kind.label, counts[kind.name], layers[kind.name]);
    });
    const dot = (colour) => {
      const mark = document.createElement('span');
      mark.className = 'dot';
      mark.style.background = colour;
      return mark;
    };
    entry(dot(data.colours.boundary), 'boundary points', formatCount(data.boundary.shown),
          layers.boundary || []);
    entry(dot(data.colours.cloud), 'other points', formatCount(data.cloud.shown) +
          (data.cloud.shown < data.cloud.candidates ? ' of ' + formatCount(data.cloud.candidates)
                                                   : ''),
          layers.cloud || []);
  }

  try {
    main();
  } catch (error) {
    fail('The view could not be drawn: ' + (error && error.message ? error.message : error));
  }
})();
