#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_api: short programs in the byte encoding that
fuzz_api.cpp decodes (one op byte, then its arguments in the order the decoder reads
them). Each seed reaches a different part of the library; the fuzzer mutates from them.
Usage: make_seeds.py OUTDIR"""
import os
import struct
import sys

OPS = dict(create_vb=0, create_ib=1, lock_vb=2, lock_ib=3, unlock_vb=4, release=5, stream=6, indices=7, fvf=8,
           render_state=9, transform=10, light=11, light_enable=12, material=13, viewport=14, scissor=15,
           begin=16, end=17, clear=18, draw=19, draw_indexed=20, draw_up=21, draw_indexed_up=22, present=23,
           reset=24, create_surface=25, set_target=26, readback=27, lock_rect=28, query=29, stage_state=30,
           clip_plane=32, back_buffer=33, color_fill=34, stretch=35)
NAN, INF = 10, 11  # indices into the decoder's table of awkward floats


def u8(v): return struct.pack('<B', v & 0xFF)
def u16(v): return struct.pack('<H', v & 0xFFFF)
def u32(v): return struct.pack('<I', v & 0xFFFFFFFF)
def f(v): return b'\xff' + struct.pack('<f', v)   # a float given by value
def special(i): return u8(i)                      # a float from the decoder's table
def op(name, *args): return u8(OPS[name]) + b''.join(args)


def floats(values): return b''.join(f(v) if isinstance(v, float) else v for v in values)


def color(c): return b'\xff' + struct.pack('<I', c)  # a D3DCOLOR read through f32


IDENTITY = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]
PERSPECTIVE = [1.8, 0.0, 0.0, 0.0, 0.0, 2.4, 0.0, 0.0, 0.0, 0.0, 1.001, 1.0, 0.0, 0.0, -0.1, 0.0]
VIEW = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 4.0, 1.0]


def tl_triangle(x=(2.0, 40.0, 2.0), y=(2.0, 2.0, 30.0)):
    out = []
    for i in range(3):
        out += [x[i], y[i], 0.5, 1.0, color(0xff30a0ff)]
    return floats(out) + b'\x00'


def lit_vertices(count, bad=None):
    out = []
    for i in range(count):
        px, py = (-1.0 if i % 2 == 0 else 1.0), (-1.0 if (i // 2) % 2 == 0 else 1.0)
        vertex = [px, py, 0.0, 0.0, 0.0, -1.0]
        if bad is not None and i == 1:
            vertex = [special(bad)] * 3 + vertex[3:]
        out += vertex
    return floats(out)


def point_light():  # Type then Diffuse, Specular, Ambient, Position, Direction, Range, Falloff, Att0-2, Theta, Phi
    body = [1.0, 1.0, 1.0, 1.0] + [0.5] * 4 + [0.1] * 4 + [0.0, 0.0, -3.0] + [0.0, 0.0, 1.0] + \
           [20.0, 1.0, 1.0, 0.0, 0.0, 0.5, 1.0]
    return u8(1) + floats(body) + u8(0) + u8(0)   # point light; index byte != 0xFF, then index 0


def material():
    return floats([0.8, 0.6, 0.4, 1.0, 0.2, 0.2, 0.2, 1.0, 1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 16.0])


def draw_tl(extra=b''):
    return (op('fvf', u8(2)) + op('begin') + op('draw_up', u8(4), u8(1), u8(20), tl_triangle()) + extra +
            op('end') + op('present'))


def lit_buffer(bad=None):
    n = 4
    return (op('create_vb', u8(0), u16(n * 24), u8(0), u8(0), u8(1), u8(0), u8(1)) +   # managed, XYZ|NORMAL
            op('lock_vb', u8(0), u16(0), u16(0), u8(0), lit_vertices(n, bad), u8(1)) +
            op('stream', u8(0), u8(1), u8(0), u8(0), u8(24)) +
            op('fvf', u8(0)) + op('light', point_light()) + op('light_enable', u8(0), u8(1)) +
            op('material', material()) +
            op('transform', u8(1), floats(PERSPECTIVE), u8(1)) + op('transform', u8(0), floats(VIEW), u8(1)) +
            op('render_state', u8(22), u8(1)) +                                                # CULLMODE NONE
            op('begin') + op('clear', floats([]), u16(0) * 8, u8(0), u8(3), u32(0xff000000), special(2), u8(0)) +
            op('draw', u8(5), u16(0), u16(2)) + op('end') + op('present'))


def indexed():
    return (lit_buffer() +
            op('create_ib', u8(0), u16(12), u8(0), u8(1), u8(1)) +                             # INDEX16, managed
            op('lock_ib', u8(0), u16(0), u16(0), struct.pack('<6H', 0, 1, 2, 2, 1, 3)) +
            op('indices', u8(1), u8(0)) + op('begin') +
            op('draw_indexed', u8(4), u16(0), u16(0), u16(4), u16(0), u16(2)) + op('end') + op('present'))


def surfaces():
    return (op('create_surface', u8(0), u8(32), u8(32), u8(0), u8(0), u8(1)) +               # lockable RT
            op('create_surface', u8(1), u8(32), u8(32), u8(0), u8(2), u8(2)) +               # sysmem plain
            op('set_target', u8(1), u8(0), u8(0)) + op('clear', u16(0) * 8, u8(0), u8(1), u32(0xff00ff00),
                                                       special(2), u8(0)) +
            draw_tl() + op('readback', u8(0), u8(1), u8(0)) +
            op('lock_rect', u8(1), u8(2), u8(2), u8(10), u8(10), u8(0), b'\x7f' * 64) +
            op('stretch', u8(0), u8(1), u8(0), u8(0), u8(16), u8(16), u8(1)) +
            op('color_fill', u8(0), u32(0xff123456)) + op('back_buffer', u8(2), u8(0)) +
            op('readback', u8(2), u8(1), u8(1)))


def lost_device():
    return (op('create_vb', u8(1), u16(256), u8(0), u8(0), u8(0), u8(0)) +                    # D3DPOOL_DEFAULT
            op('reset', u8(40), u8(24), u8(0), u8(1), u8(0)) + draw_tl() + op('present') +
            op('release', u8(0), u8(1)) + op('reset', u8(40), u8(24), u8(0), u8(1), u8(0)) + draw_tl())


def queries():
    return (op('query', u8(0), u8(1)) + op('query', u8(0), u8(1), u8(1)) + draw_tl() +
            op('query', u8(0), u8(1), u8(2)) + op('query', u8(0), u8(0), u8(4), u8(0)))


def states():
    out = b''
    for state, value in [(7, 1), (14, 1), (27, 1), (19, 5), (20, 6), (8, 2), (9, 1), (29, 1), (137, 0),
                         (145, 1), (147, 2), (154, 0xFE), (174, 1), (168, 0x07)]:
        out += op('render_state', u8(state), u8(value)) + (f(3.0) if value == 0xFE else b'')
    return out + op('scissor', u16(4), u16(4), u16(30), u16(20)) + op('viewport', u8(4), u8(4), u8(30), u8(20),
                                                                     special(0), special(2)) + draw_tl()


SEEDS = {
    'tl_triangle': u8(0) + draw_tl(),
    'lit_buffer': u8(0) + lit_buffer(),
    'lit_buffer_nan': u8(1) + lit_buffer(bad=NAN),
    'lit_buffer_inf': u8(0) + lit_buffer(bad=INF),
    'indexed': u8(0) + indexed(),
    'surfaces': u8(0) + surfaces(),
    'lost_device': u8(0) + lost_device(),
    'queries': u8(1) + queries(),
    'states': u8(0) + states(),
    'lines_points': u8(0) + op('fvf', u8(2)) + op('begin') + op('draw_up', u8(2), u8(2), u8(20), tl_triangle()) +
                    op('draw_up', u8(1), u8(3), u8(20), tl_triangle()) + op('end'),
}

if __name__ == '__main__':
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    for name, data in SEEDS.items():
        with open(os.path.join(out, name), 'wb') as fh:
            fh.write(data)
    print(f'{len(SEEDS)} seeds in {out}')
