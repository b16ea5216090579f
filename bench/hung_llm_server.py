#!/usr/bin/env python3
"""An OpenAI-compatible server that is down in the worst way: it accepts
every connection and never answers. Measures what a hung LLM costs a turn:

    python3 bench/hung_llm_server.py 18777 &
    SIL_LLM_URL=http://127.0.0.1:18777/v1 SIL_LLM_MODEL=hung SIL_LLM_TIMEOUT_S=2 \
        sil --threads 2 bench turn --turns 300 --llm openai
    sil --threads 2 bench turn --turns 300 --llm rules

It prints each connection it holds on standard error.
"""
import socket
import sys

server = socket.socket()
server.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
server.bind(("127.0.0.1", int(sys.argv[1]) if len(sys.argv) > 1 else 18777))
server.listen(64)
held = []
while True:
    conn, _ = server.accept()
    held.append(conn)
    print(f"holding connection {len(held)}", file=sys.stderr, flush=True)
