"""A loopback stand-in for the external models of the experiment specs: an OpenAI-compatible
server answering /v1/chat/completions with a reflection that fits the request's own JSON Schema
(the task, outcome and codes it allows: a VLM under constrained decoding) and /v1/embeddings
with a deterministic 16-D vector per input. Each request's model name goes to LOG, one a line.
  fake_openai_server.py PORT_FILE LOG
"""
import hashlib
import json
import sys
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer


def reflection(schema):
    """A failure where the schema allows one (the observed outcome, when it names it)."""
    p = schema["properties"]
    outcomes = p["outcome"]["enum"]
    outcome = "failure" if "failure" in outcomes else outcomes[0]
    codes = p["primary_error"]["properties"]["code"]["enum"]
    code = "drift_from_goal" if outcome == "failure" and "drift_from_goal" in codes else codes[0]
    frames = p["key_frame_indices"]
    return {"task": p["task"]["enum"][0], "outcome": outcome,
            "primary_error": {"code": code, "explanation": "The gripper missed the target."},
            "secondary_factors": [], "key_frame_indices": [0] * max(1, frames["minItems"]),
            "suggested_fix": "Move the gripper to the target first.", "confidence": 0.5,
            "summary": "The arm moved but did not reach the target."}


def vector(text):
    digest = hashlib.sha256(text.encode()).digest()
    return [b / 255.0 - 0.5 for b in digest[:16]]


class Handler(BaseHTTPRequestHandler):
    def do_POST(self):
        body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
        with open(sys.argv[2], "a") as log:
            log.write(f"{self.path} {body.get('model', '')}\n")
        if self.path.endswith("/chat/completions"):
            fmt = body.get("response_format")
            text = json.dumps(reflection(fmt["json_schema"]["schema"])) if fmt else \
                "The arm moved but did not reach the target."
            reply = {"choices": [{"message": {"role": "assistant", "content": text}}]}
        else:
            reply = {"object": "list", "data": [
                {"object": "embedding", "index": i, "embedding": vector(t)}
                for i, t in enumerate(body["input"])]}
        data = json.dumps(reply).encode()
        self.send_response(200)
        self.send_header("Content-Type", "application/json")
        self.send_header("Content-Length", str(len(data)))
        self.end_headers()
        self.wfile.write(data)

    def log_message(self, *args):
        pass


server = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
with open(sys.argv[1], "w") as f:
    f.write(str(server.server_address[1]))
server.serve_forever()
