// WebGL2 drawing for the putar demo. Drawing only: every matrix comes from the wasm module
// (view-projection, model matrices); this file uploads vertex data and issues draw calls.

const VERT = `#version 300 es
in vec3 a_pos;
in vec3 a_nrm;
uniform mat4 u_view_proj;
uniform mat4 u_model;
uniform float u_point_size;
out vec3 v_nrm;
void main() {
  v_nrm = mat3(u_model) * a_nrm;
  gl_Position = u_view_proj * u_model * vec4(a_pos, 1.0);
  gl_PointSize = u_point_size;
}`;

const FRAG = `#version 300 es
precision mediump float;
in vec3 v_nrm;
uniform vec4 u_color;
uniform float u_lit;
out vec4 out_color;
void main() {
  float shade = 1.0;
  if (u_lit > 0.5) {
    vec3 n = normalize(v_nrm);
    shade = 0.45 + 0.55 * max(dot(n, normalize(vec3(0.4, 0.9, 0.3))), 0.0);
  }
  out_color = vec4(u_color.rgb * shade, u_color.a);
}`;

const IDENTITY = new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);

function compile(gl, type, src) {
  const s = gl.createShader(type);
  gl.shaderSource(s, src);
  gl.compileShader(s);
  if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) {
    throw new Error(`shader compile failed: ${gl.getShaderInfoLog(s)}`);
  }
  return s;
}

/** Axis-aligned box [min, max] as 36 vertices with face normals (model-space data). */
function box(min, max) {
  const [x0, y0, z0] = min;
  const [x1, y1, z1] = max;
  const faces = [
    [[1, 0, 0], [[x1, y0, z0], [x1, y1, z0], [x1, y1, z1], [x1, y0, z1]]],
    [[-1, 0, 0], [[x0, y0, z1], [x0, y1, z1], [x0, y1, z0], [x0, y0, z0]]],
    [[0, 1, 0], [[x0, y1, z0], [x0, y1, z1], [x1, y1, z1], [x1, y1, z0]]],
    [[0, -1, 0], [[x0, y0, z1], [x0, y0, z0], [x1, y0, z0], [x1, y0, z1]]],
    [[0, 0, 1], [[x1, y0, z1], [x1, y1, z1], [x0, y1, z1], [x0, y0, z1]]],
    [[0, 0, -1], [[x0, y0, z0], [x0, y1, z0], [x1, y1, z0], [x1, y0, z0]]],
  ];
  const out = [];
  for (const [n, q] of faces) {
    for (const i of [0, 1, 2, 0, 2, 3]) out.push(...q[i], ...n);
  }
  return out;
}

function gridLines(half, step) {
  // Short segments rather than long lines: a line crossing the camera plane is clipped
  // unreliably by some software rasterizers.
  const out = [];
  for (let v = -half; v <= half; v += step) {
    for (let u = -half; u < half; u += step) {
      out.push(v, 0, u, 0, 1, 0, v, 0, u + step, 0, 1, 0);
      out.push(u, 0, v, 0, 1, 0, u + step, 0, v, 0, 1, 0);
    }
  }
  return out;
}

export class Renderer {
  constructor(canvas) {
    const gl = canvas.getContext('webgl2', { antialias: true });
    if (!gl) throw new Error('WebGL2 is not available in this browser');
    this.gl = gl;
    this.canvas = canvas;
    const prog = gl.createProgram();
    gl.attachShader(prog, compile(gl, gl.VERTEX_SHADER, VERT));
    gl.attachShader(prog, compile(gl, gl.FRAGMENT_SHADER, FRAG));
    gl.bindAttribLocation(prog, 0, 'a_pos');
    gl.bindAttribLocation(prog, 1, 'a_nrm');
    gl.linkProgram(prog);
    if (!gl.getProgramParameter(prog, gl.LINK_STATUS)) {
      throw new Error(`shader link failed: ${gl.getProgramInfoLog(prog)}`);
    }
    this.prog = prog;
    this.u = {};
    for (const name of ['u_view_proj', 'u_model', 'u_color', 'u_lit', 'u_point_size']) {
      this.u[name] = gl.getUniformLocation(prog, name);
    }
    this.grid = this.mesh(gridLines(20, 1));
    this.axes = {
      x: this.mesh([0, 0.01, 0, 0, 1, 0, 3, 0.01, 0, 0, 1, 0]),
      z: this.mesh([0, 0.01, 0, 0, 1, 0, 0, 0.01, 3, 0, 1, 0]),
    };
    // The character: a body, a head, and a nose pointing along its local +Z (its forward).
    this.body = this.mesh(box([-0.35, 0, -0.22], [0.35, 1.2, 0.22]));
    this.head = this.mesh(box([-0.22, 1.25, -0.2], [0.22, 1.65, 0.2]));
    this.nose = this.mesh(box([-0.08, 1.38, 0.2], [0.08, 1.5, 0.45]));
    this.marker = this.mesh(box([-0.3, 0, -0.3], [0.3, 2.4, 0.3]));
    // The ◆ on top of the marker: an octahedron, drawn unlit (its normals are unused).
    const oct = [[0, 3.4, 0], [0, 2.6, 0], [0.32, 3, 0], [-0.32, 3, 0], [0, 3, 0.32], [0, 3, -0.32]];
    const octFaces = [[0, 2, 4], [0, 4, 3], [0, 3, 5], [0, 5, 2], [1, 4, 2], [1, 3, 4], [1, 5, 3], [1, 2, 5]];
    this.diamond = this.mesh(octFaces.flatMap((f) => f.flatMap((i) => [...oct[i], 0, 1, 0])));
    this.slerpPath = this.dynamicMesh();
    this.eulerPath = this.dynamicMesh();
    gl.enable(gl.DEPTH_TEST);
  }

  mesh(data) {
    const gl = this.gl;
    const vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    const buf = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, buf);
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(data), gl.STATIC_DRAW);
    gl.enableVertexAttribArray(0);
    gl.vertexAttribPointer(0, 3, gl.FLOAT, false, 24, 0);
    gl.enableVertexAttribArray(1);
    gl.vertexAttribPointer(1, 3, gl.FLOAT, false, 24, 12);
    gl.bindVertexArray(null);
    return { vao, buf, count: data.length / 6 };
  }

  dynamicMesh() {
    const gl = this.gl;
    const vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    const buf = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, buf);
    gl.enableVertexAttribArray(0);
    gl.vertexAttribPointer(0, 3, gl.FLOAT, false, 12, 0);
    gl.disableVertexAttribArray(1);
    gl.vertexAttrib3f(1, 0, 1, 0);
    gl.bindVertexArray(null);
    return { vao, buf, count: 0 };
  }

  /** Upload a polyline of xyz points (a Float32Array view into wasm memory is copied). */
  setPath(path, points) {
    const gl = this.gl;
    gl.bindBuffer(gl.ARRAY_BUFFER, path.buf);
    gl.bufferData(gl.ARRAY_BUFFER, points, gl.DYNAMIC_DRAW);
    path.count = points.length / 3;
  }

  resize() {
    const dpr = Math.min(window.devicePixelRatio || 1, 2);
    const w = Math.max(1, Math.round(this.canvas.clientWidth * dpr));
    const h = Math.max(1, Math.round(this.canvas.clientHeight * dpr));
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = w;
      this.canvas.height = h;
    }
    return [w, h];
  }

  draw(m, color, model, mode, lit, pointSize = 1) {
    const gl = this.gl;
    gl.uniformMatrix4fv(this.u.u_model, false, model);
    gl.uniform4fv(this.u.u_color, color);
    gl.uniform1f(this.u.u_lit, lit ? 1 : 0);
    gl.uniform1f(this.u.u_point_size, pointSize);
    gl.bindVertexArray(m.vao);
    gl.drawArrays(mode, 0, m.count);
  }

  /** Draw one frame. `f` holds Float32Array views: viewProj, character, marker (4×4 column-major). */
  render(f) {
    const gl = this.gl;
    gl.viewport(0, 0, this.canvas.width, this.canvas.height);
    gl.clearColor(0.11, 0.12, 0.14, 1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.useProgram(this.prog);
    gl.uniformMatrix4fv(this.u.u_view_proj, false, f.viewProj);
    this.draw(this.grid, [0.32, 0.35, 0.4, 1], IDENTITY, gl.LINES, false);
    this.draw(this.axes.x, [0.8, 0.3, 0.3, 1], IDENTITY, gl.LINES, false);
    this.draw(this.axes.z, [0.3, 0.4, 0.85, 1], IDENTITY, gl.LINES, false);
    this.draw(this.body, [0.35, 0.7, 0.45, 1], f.character, gl.TRIANGLES, true);
    this.draw(this.head, [0.85, 0.78, 0.62, 1], f.character, gl.TRIANGLES, true);
    this.draw(this.nose, [0.95, 0.55, 0.2, 1], f.character, gl.TRIANGLES, true);
    this.draw(this.marker, [0.95, 0.85, 0.15, 1], f.marker, gl.TRIANGLES, true);
    this.draw(this.diamond, [1, 0.62, 0.1, 1], f.marker, gl.TRIANGLES, false);
    // The swing paths are drawn on top so they are never hidden by the character.
    gl.disable(gl.DEPTH_TEST);
    if (this.eulerPath.count > 1) {
      this.draw(this.eulerPath, [0.13, 0.78, 1, 1], IDENTITY, gl.LINE_STRIP, false);
      this.draw(this.eulerPath, [0.13, 0.78, 1, 1], IDENTITY, gl.POINTS, false, 4);
    }
    if (this.slerpPath.count > 1) {
      this.draw(this.slerpPath, [1, 0.125, 0.125, 1], IDENTITY, gl.LINE_STRIP, false);
      this.draw(this.slerpPath, [1, 0.125, 0.125, 1], IDENTITY, gl.POINTS, false, 5);
    }
    gl.enable(gl.DEPTH_TEST);
    gl.bindVertexArray(null);
  }
}
