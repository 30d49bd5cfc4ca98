// poinsot HTML viewer (io/html_viewer.h), run after three.js, GLTFLoader and OrbitControls.
// Reads the page data (#poinsot-data: the GLB in base64 and which node belongs to which
// result), draws the scene with orbit/zoom/pan, makes the results table sortable and shows
// one result alone when its row is clicked. Without WebGL it shows the text fallback. When
// done it sets data-state on <body> ("ready", "no-webgl" or "error") and data-loaded (the
// results whose parts were found in the scene), which the browser test reads.
(function () {
  'use strict';
  var body = document.body;
  var data = JSON.parse(document.getElementById('poinsot-data').textContent);
  var rows = Array.prototype.slice.call(document.querySelectorAll('#results tbody tr'));

  // --- the results table: sorting and selection (works with or without WebGL) ---
  var selected = -1;
  var showResult = function () {};
  function select(index) {
    selected = index;
    rows.forEach(function (row) { row.classList.toggle('selected', Number(row.dataset.result) === index); });
    showResult(index);
  }
  rows.forEach(function (row) {
    row.addEventListener('click', function () { select(Number(row.dataset.result)); });
  });
  document.getElementById('show-all').addEventListener('click', function () { select(-1); });
  var headings = Array.prototype.slice.call(document.querySelectorAll('#results thead th'));
  headings.forEach(function (heading, column) {
    heading.addEventListener('click', function () {
      var up = !heading.classList.contains('sorted-up');
      headings.forEach(function (h) { h.classList.remove('sorted-up', 'sorted-down'); });
      heading.classList.add(up ? 'sorted-up' : 'sorted-down');
      var key = function (row) { return row.children[column].dataset.value; };
      var tbody = document.querySelector('#results tbody');
      rows.slice().sort(function (a, b) {
        var x = key(a), y = key(b);
        if (x === '' || y === '') return x === y ? 0 : (x === '' ? 1 : -1);  // unmeasured last
        var nx = Number(x), ny = Number(y);
        var order = (!isNaN(nx) && !isNaN(ny)) ? nx - ny : (x < y ? -1 : x > y ? 1 : 0);
        return up ? order : -order;
      }).forEach(function (row) { tbody.appendChild(row); });
    });
  });

  // --- the 3D view ---
  function webglAvailable() {
    try {
      var probe = document.createElement('canvas');
      return !!(window.WebGLRenderingContext && (probe.getContext('webgl') || probe.getContext('experimental-webgl')));
    } catch (e) {
      return false;
    }
  }
  if (!webglAvailable()) {
    document.getElementById('fallback').hidden = false;
    document.getElementById('hint').hidden = true;
    body.dataset.state = 'no-webgl';
    return;
  }

  var view = document.getElementById('view');
  var canvas = document.getElementById('canvas');
  var renderer = new THREE.WebGLRenderer({ canvas: canvas, antialias: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(0xf4f5f7, 1);
  var scene = new THREE.Scene();
  var camera = new THREE.PerspectiveCamera(35, 1, 0.001, 1000);
  camera.up.set(0, 0, 1);  // poinsot's z is up (the table is z = const)
  scene.add(new THREE.HemisphereLight(0xffffff, 0x888899, 0.75));
  var headlight = new THREE.DirectionalLight(0xffffff, 0.55);
  camera.add(headlight);
  scene.add(camera);
  var controls = new THREE.OrbitControls(camera, canvas);

  function render() { renderer.render(scene, camera); }
  function resize() {
    var width = Math.max(1, view.clientWidth), height = Math.max(1, view.clientHeight);
    renderer.setSize(width, height, false);
    camera.aspect = width / height;
    camera.updateProjectionMatrix();
    render();
    var rect = canvas.getBoundingClientRect();  // where the browser test looks for the drawing
    body.dataset.canvas = [rect.left, rect.top, rect.width, rect.height].map(Math.round).join(',');
  }
  controls.addEventListener('change', render);
  window.addEventListener('resize', resize);

  var binary = atob(data.glb);
  var bytes = new Uint8Array(binary.length);
  for (var i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);

  new THREE.GLTFLoader().parse(bytes.buffer, '', function (gltf) {
    var byName = {};
    gltf.scene.traverse(function (object) { if (object.isMesh) byName[object.name] = object; });
    data.parts.forEach(function (part) {
      var mesh = byName[part.node];
      if (mesh && part.opacity < 1) {
        mesh.material.transparent = true;
        mesh.material.opacity = part.opacity;
        mesh.material.depthWrite = false;
      }
    });
    var loaded = 0;
    var resultMeshes = data.results.map(function (nodes) {
      var meshes = nodes.map(function (node) { return byName[node]; }).filter(Boolean);
      if (meshes.length === nodes.length) ++loaded;
      return meshes;
    });
    scene.add(gltf.scene);
    showResult = function (index) {
      var shown = 0;
      resultMeshes.forEach(function (meshes, k) {
        meshes.forEach(function (mesh) { mesh.visible = index < 0 || k === index; });
        if (meshes.length > 0 && meshes[0].visible) ++shown;
      });
      body.dataset.shown = index < 0 ? 'all' : String(index + 1);  // what is drawn, for the browser test
      body.dataset.shownResults = String(shown);
      render();
    };

    // frame everything: the camera looks at the centre from the front, a little above
    var box = new THREE.Box3().setFromObject(gltf.scene);
    if (box.isEmpty()) box.set(new THREE.Vector3(-1, -1, -1), new THREE.Vector3(1, 1, 1));
    var centre = box.getCenter(new THREE.Vector3());
    var radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 1e-9);
    camera.near = radius / 100;
    camera.far = radius * 100;
    camera.position.copy(centre).add(new THREE.Vector3(1.2, -2.0, 1.1).normalize().multiplyScalar(radius * 3.2));
    controls.target.copy(centre);
    controls.update();
    resize();
    // "page.html#result=K" opens with result K (1-based) shown alone
    var wanted = /^#result=(\d+)$/.exec(window.location.hash);
    if (wanted && Number(wanted[1]) >= 1 && Number(wanted[1]) <= resultMeshes.length) select(Number(wanted[1]) - 1);
    body.dataset.loaded = String(loaded);
    body.dataset.state = 'ready';
  }, function (error) {
    body.dataset.state = 'error';
    console.error('poinsot viewer: the embedded scene could not be read: ' + (error && error.message ? error.message : error));
  });
})();
