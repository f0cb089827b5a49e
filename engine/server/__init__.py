"""``bt-action serve`` and ``bt-action view``: the HTTP + WebSocket server and the browser view of a tree.

``app`` (Starlette routes, sessions, errors), ``store`` (SQLite), ``events`` (tick events, the schema
``schemas/tick.schema.json``), ``openapi`` (the API's description) and ``static/`` (the page).
"""
