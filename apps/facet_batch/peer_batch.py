#!/usr/bin/env python3
"""The batch benchmark's peer: the OpenGL peer of apps/facet_bench/peer_gl.py (its shaders, its
sphere and its projection, imported from it) rendering N images of the lecture sphere one after
another in one process and saving each as a PNG the way peer_gl.py --out does (Pillow, RGBA,
flipped to top-down). Prints one line: images, seconds, images/s and the time to the first image.
usage: peer_batch.py OUT_DIR [--count 200] [--size 512] [--method phong|gouraud] [--turntable]"""
import argparse, math, os, sys, time

START = time.perf_counter()
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'facet_bench'))
import numpy as np, moderngl  # noqa: E402
from PIL import Image  # noqa: E402
import peer_gl  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('out_dir')
    ap.add_argument('--count', type=int, default=200)
    ap.add_argument('--size', type=int, default=512)
    ap.add_argument('--seg', type=int, default=64)
    ap.add_argument('--method', default='phong', choices=['phong', 'gouraud'])
    ap.add_argument('--turntable', action='store_true',
                    help='image i views the sphere from i * 360 / count degrees about +Y')
    a = ap.parse_args()
    os.makedirs(a.out_dir, exist_ok=True)

    ctx = moderngl.create_standalone_context(backend='egl')
    vs, fs = {'phong': (peer_gl.VS_PHONG, peer_gl.FS_PHONG),
              'gouraud': (peer_gl.VS_GOURAUD, peer_gl.FS_GOURAUD)}[a.method]
    prog = ctx.program(vertex_shader=vs, fragment_shader=fs)
    pos, idx = peer_gl.sphere(a.seg)
    vbo = ctx.buffer(np.hstack([pos, pos]).astype('f4').tobytes())
    ibo = ctx.buffer(idx.tobytes())
    vao = ctx.vertex_array(prog, [(vbo, '3f 3f', 'vPosition', 'vNormal')], ibo)
    mv = np.eye(4, dtype='f4'); mv[2, 3] = -3.0
    prog['ModelView'].write(mv.T.copy().tobytes())
    prog['Projection'].write(peer_gl.persp(math.radians(45), 1, 0.1, 100).T.copy().tobytes())
    for k, v in [('LightPosition', (2.0, 2.0, 1.0, 1.0)), ('DiffuseProduct', (0.8, 0.3, 0.2, 1)),
                 ('SpecularProduct', (1, 1, 1, 1)), ('Shininess', 100.0),
                 ('AmbientProduct', (0.1, 0.1, 0.1, 1))]:
        if k in prog:
            prog[k].value = v
    fbo = ctx.simple_framebuffer((a.size, a.size)); fbo.use(); ctx.enable(moderngl.DEPTH_TEST)

    first = None
    t0 = time.perf_counter()
    for i in range(a.count):
        if a.turntable:  # the camera orbits: ModelView = T(0, 0, -3) * Ry(-angle)
            t = -2 * math.pi * i / a.count
            r = np.array([[math.cos(t), 0, math.sin(t), 0], [0, 1, 0, 0],
                          [-math.sin(t), 0, math.cos(t), 0], [0, 0, 0, 1]], 'f4')
            prog['ModelView'].write((mv @ r).T.copy().tobytes())
        fbo.clear(0, 0, 0, 1); vao.render(); ctx.finish()
        data = fbo.read(components=4)
        path = os.path.join(a.out_dir, f'peer_{i:04d}.png')
        Image.frombytes('RGBA', (a.size, a.size), data).transpose(Image.FLIP_TOP_BOTTOM).save(path)
        if first is None:
            first = time.perf_counter() - START
    seconds = time.perf_counter() - t0
    print(f'peer=moderngl-llvmpipe+pillow images={a.count} size={a.size} method={a.method} '
          f'seconds={seconds:.3f} images_per_s={a.count / seconds:.2f} first_image_s={first:.3f}')


if __name__ == '__main__':
    main()
