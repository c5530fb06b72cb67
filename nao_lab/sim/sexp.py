"""The league servers' wire format: messages framed by a 4-byte big-endian length, bodies of
S-expressions (``(time (now 88.73))(GS (t 0.0)(pm BeforeKickOff))...``).

``parse`` gives the top-level expressions as nested lists of ``bytes`` atoms; ``frame`` and
``read_frame`` put a message on a stream socket and take one off it.
"""

from __future__ import annotations

import re
import socket
import struct

MAX_MESSAGE = 1 << 24  # bytes: a length above this is a corrupt stream, not a message


class ProtocolError(Exception):
    """The peer sent something that is not the protocol (a corrupt frame, unbalanced brackets)."""


_TOKEN = re.compile(rb"[()]|[^() \t\r\n]+")  # a bracket, or an atom: the run of bytes between brackets and blanks


def parse(data: bytes) -> list:
    """The top-level S-expressions of ``data``: each a list of atoms (bytes) and lists."""
    stack: list[list] = [[]]
    top = stack[0]
    for token in _TOKEN.findall(data):  # the scan in C: a monitor message is thousands of tokens a cycle
        if token == b"(":
            stack.append([])
        elif token == b")":
            if len(stack) == 1:
                raise ProtocolError(f"unbalanced ')' in {data[:80]!r}")
            done = stack.pop()
            stack[-1].append(done)
        else:
            stack[-1].append(token)
    if len(stack) != 1:
        raise ProtocolError(f"unbalanced '(' in {data[:80]!r}")
    return top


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
