"""The league servers' wire format: messages framed by a 4-byte big-endian length, bodies of
S-expressions (``(time (now 88.73))(GS (t 0.0)(pm BeforeKickOff))...``).

``parse`` gives the top-level expressions as nested lists of ``bytes`` atoms; ``frame`` and
``read_frame`` put a message on a stream socket and take one off it.
"""

from __future__ import annotations

import socket
import struct

MAX_MESSAGE = 1 << 24  # bytes: a length above this is a corrupt stream, not a message


class ProtocolError(Exception):
    """The peer sent something that is not the protocol (a corrupt frame, unbalanced brackets)."""


def parse(data: bytes) -> list:
    """The top-level S-expressions of ``data``: each a list of atoms (bytes) and lists."""
    stack: list[list] = [[]]
    atom = bytearray()
    for byte in data:
        if byte in b"() \t\r\n":
            if atom:
                stack[-1].append(bytes(atom))
                atom.clear()
            if byte == 0x28:  # (
                stack.append([])
            elif byte == 0x29:  # )
                if len(stack) == 1:
                    raise ProtocolError(f"unbalanced ')' in {data[:80]!r}")
                done = stack.pop()
                stack[-1].append(done)
        else:
            atom.append(byte)
    if len(stack) != 1:
        raise ProtocolError(f"unbalanced '(' in {data[:80]!r}")
    if atom:
        stack[0].append(bytes(atom))
    return stack[0]


def frame(body: bytes) -> bytes:
    return struct.pack(">I", len(body)) + body


def _read_exactly(sock: socket.socket, n: int) -> bytes:
    chunks, got = [], 0
    while got < n:
        chunk = sock.recv(n - got)
        if not chunk:
            raise ConnectionError("the server closed the connection")
        chunks.append(chunk)
        got += len(chunk)
    return b"".join(chunks)


def read_frame(sock: socket.socket) -> bytes:
    (n,) = struct.unpack(">I", _read_exactly(sock, 4))
    if n > MAX_MESSAGE:
        raise ProtocolError(f"a message of {n} bytes: the stream is corrupt")
    return _read_exactly(sock, n)
