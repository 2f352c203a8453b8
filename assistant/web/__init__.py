"""The browser view (`robot-assistant serve`): a FastAPI + uvicorn app around one robot session.

``messages`` (the WebSocket contract), ``security`` (loopback, token, origin), ``service`` (the
session's worker thread and its job queue), ``state`` (what every tab is shown), ``views`` and
``frames`` (images, outlines, the map, live frames), ``hub`` (the open tabs), ``app`` (the routes),
``static/`` (the page).
"""
