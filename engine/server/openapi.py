"""The OpenAPI 3.1 description of ``bt-action serve`` (served at ``/openapi.json``)."""

from __future__ import annotations

import functools
import json
from typing import Any

from ..config.resources import schemas_dir


def _error(description: str) -> dict[str, Any]:
    return {"description": description, "content": {"application/json": {"schema": {"$ref": "#/components/schemas/Error"}}}}


def _json(schema: str, description: str) -> dict[str, Any]:
    return {"description": description, "content": {"application/json": {"schema": {"$ref": f"#/components/schemas/{schema}"}}}}


SID = {"name": "sid", "in": "path", "required": True, "schema": {"type": "string", "pattern": "^[0-9a-f]{32}$"}}
COMMON = {"401": _error("missing or wrong API key (when the server has one)")}

REPLY = {
    "type": "object",
    "description": "The robot's answer to one message (engine.runtime.session.Reply).",
    "required": ["text", "session", "turn", "message_id", "done", "trace", "notes", "calls"],
    "properties": {
        "text": {"type": "string", "description": "What the robot says."},
        "category": {"type": ["string", "null"], "description": "clear, ambiguous, modification, infeasible, fallback"},
        "plan": {"type": ["object", "null"], "description": "The plan executed this turn (the paper's JSON)."},
        "task": {"type": ["string", "null"]},
        "done": {"type": "boolean"},
        "error": {"type": ["string", "null"], "description": "The LLM failure that ended the turn, if any."},
        "proposal": {"type": ["object", "null"]},
        "proposal_problems": {"type": "array", "items": {"type": "string"}},
        "trace": {"type": "array", "items": {"type": "array", "prefixItems": [{"type": "string"}, {"type": "string"}]}},
        "notes": {"type": "array", "items": {"type": "object"}},
        "calls": {"type": "array", "items": {"type": "object"}},
        "llm_calls": {"type": "integer"}, "tokens": {"type": "integer"},
        "seconds": {"type": "number", "description": "Seconds of LLM calls."},
        "wall_seconds": {"type": "number", "description": "Seconds the turn took in all."},
        "session": {"type": "string"}, "turn": {"type": "integer"}, "message_id": {"type": "string"},
        "replayed": {"type": "boolean", "description": "True: this message_id was answered before; this is that reply."},
    },
}


@functools.cache
def openapi() -> dict[str, Any]:
    """The description, with the tick event schema of ``schemas/tick.schema.json`` as ``TickEvent``."""
    tick = json.loads((schemas_dir() / "tick.schema.json").read_text(encoding="utf-8"))
    tick = {k: v for k, v in tick.items() if k not in ("$schema", "$id")}
    return {
        "openapi": "3.1.0",
        "info": {"title": "bt-action serve", "version": "1",
                 "description": "Talk to a behaviour-tree robot: create a session, send the user's messages, get "
                                "the robot's replies; stream each tick's events over a WebSocket. Sessions survive "
                                "a restart. With --api-key every request needs 'Authorization: Bearer KEY'."},
        "components": {
            "securitySchemes": {"bearer": {"type": "http", "scheme": "bearer"}},
            "schemas": {
                "Error": {"type": "object", "required": ["error"], "properties": {"error": {
                    "type": "object", "required": ["status", "code", "message"],
                    "properties": {"status": {"type": "integer"}, "code": {"type": "string"},
                                   "message": {"type": "string"}}}}},
                "Message": {"type": "object", "required": ["text"], "additionalProperties": False, "properties": {
                    "text": {"type": "string", "minLength": 1, "maxLength": 4000, "description": "What the user said."},
                    "message_id": {"type": "string", "pattern": "^[A-Za-z0-9._:-]{1,100}$",
                                   "description": "Idempotency key: sending it again returns the same reply, never a "
                                                  "second turn; after a crash mid-turn it runs the turn."}}},
                "Reply": REPLY,
                "Session": {"type": "object", "properties": {
                    "id": {"type": "string"}, "turns": {"type": "integer"}, "messages": {"type": "array"},
                    "blackboard": {"type": "object"}, "pending_proposal": {"type": ["array", "null"]},
                    "interrupted": {"type": ["object", "null"],
                                    "description": "A message whose turn a crash cut short: send it again."},
                    "busy": {"type": "boolean"}}},
                "TickEvent": tick,
            },
        },
        "security": [{"bearer": []}],
        "paths": {
            "/health": {"get": {"summary": "Is the server up", "security": [],
                                "responses": {"200": {"description": "ok"}, **COMMON}}},
            "/sessions": {
                "post": {"summary": "Start a conversation", "responses": {
                    "201": {"description": "the new session id and the robot's greeting"},
                    "413": _error("body too large"), "422": _error("fields given"), **COMMON}},
                "get": {"summary": "Every stored session id", "responses": {"200": {"description": "ids"}, **COMMON}}},
            "/sessions/{sid}": {
                "parameters": [SID],
                "get": {"summary": "A session: messages, blackboard, pending proposal, interrupted turn",
                        "responses": {"200": _json("Session", "the session"), "404": _error("unknown session"),
                                      **COMMON}},
                "delete": {"summary": "Forget a session (its transcript stays)",
                           "responses": {"200": {"description": "deleted"}, "404": _error("unknown session"),
                                         **COMMON}}},
            "/sessions/{sid}/messages": {"parameters": [SID], "post": {
                "summary": "The user says something; the reply when the tree has settled",
                "requestBody": {"required": True, "content": {"application/json": {
                    "schema": {"$ref": "#/components/schemas/Message"}}}},
                "responses": {"200": _json("Reply", "the robot's reply"), "400": _error("not JSON"),
                              "404": _error("unknown session"), "413": _error("body or text too large"),
                              "415": _error("not JSON content"), "422": _error("wrong fields or types, empty text"),
                              "502": _error("a replayed cassette has no recording for this turn"), **COMMON}}},
            "/sessions/{sid}/ticks": {"parameters": [SID], "get": {
                "summary": "Every tick event of the session's finished turns (the timeline)",
                "responses": {"200": {"description": "ticks", "content": {"application/json": {"schema": {
                    "type": "object", "properties": {"ticks": {"type": "array", "items": {
                        "$ref": "#/components/schemas/TickEvent"}}}}}}}, "404": _error("unknown session"), **COMMON}}},
            "/sessions/{sid}/events": {"parameters": [SID], "get": {
                "summary": "WebSocket: {type: hello}, then per turn {type: message} (the user's), one TickEvent per "
                           "tick as it happens, and {type: reply, reply: Reply}. Browsers pass the key as "
                           "?access_token=KEY or the page's cookie.",
                "responses": {"101": {"description": "switching to the WebSocket protocol"}}}},
            "/api/info": {"get": {"summary": "The tree (node catalogue: types, params, prompts, ports), domain, model",
                                  "responses": {"200": {"description": "info"}, **COMMON}}},
            "/api/tree.svg": {"get": {"summary": "The tree's diagram (node <title>s are node paths)",
                                      "responses": {"200": {"description": "SVG"}, **COMMON}}},
            "/api/transcript": {"get": {"summary": "bt-action view only: the transcript's messages and tick events",
                                        "responses": {"200": {"description": "timeline"}, **COMMON}}},
        },
    }
