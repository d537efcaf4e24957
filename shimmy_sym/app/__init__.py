"""The interactive explorer: move a parameter, see the boundaries and critical speeds follow.

``shimmy app`` serves it on 127.0.0.1 (:func:`serve`); :func:`explore` shows the same view in a Jupyter
notebook.  The computation of an update is :mod:`shimmy_sym.app.session` (no web framework); the page is
:mod:`shimmy_sym.app.view` (Panel, the optional extra ``shimmy_sym[app]``), imported only when a view is made.
"""
from __future__ import annotations

__all__ = ["explore", "serve", "LOOPBACK"]

#: host names that only this machine can reach
LOOPBACK = ("127.0.0.1", "localhost", "::1")


def _panel():
    try:
        import panel as pn
    except ImportError:
        raise ValueError("the explorer needs Panel: pip install 'shimmy_sym[app]'") from None
    return pn


def explore(model=None, params=None, **values):
    """The explorer's view for a Jupyter notebook (a Panel layout; display it as the cell's result).

    Parameters
    ----------
    model : LinearModel, optional
        The model shown first (the book's models are offered beside it); default the trailing wheel.
    params : Parameters, optional
        A dimensional set: its SI quantities become the controls (the model must be trailing_wheel or
        yaw_lateral).
    **values
        Values of the first view: parameters of ``model`` (non-dimensional), or SI quantities with ``params``.

    Returns
    -------
    panel.layout.Row
        The page; its first update runs when it is displayed.

    Examples
    --------
    >>> import shimmy_sym as ss
    >>> ss.explore(ss.model("trailing_wheel"), k=0.1)        # doctest: +SKIP
    """
    pn = _panel()
    pn.extension()
    from shimmy_sym.app.view import Explorer, book_models
    from shimmy_sym.numeric.base import require_model
    models = book_models()
    initial = None
    header = None
    if model is not None:
        model = require_model(model)
        match = [label for label, m in models.items() if m.key == model.key]
        if match:
            initial = match[0]
        else:
            initial = f"{model.title} ({model.key})"
            models = {initial: model, **models}
    if params is not None:
        if model is None:
            raise ValueError("explore(params=...) needs the model of the set (trailing_wheel or yaw_lateral)")
        header = {"model": model.name, "tyre": model.tyre, "name": params.name}
        initial = None
    return Explorer(models, params=params, header=header, initial=initial, **values).servable()


def serve(models=None, params=None, header=None, host: str = "127.0.0.1", port: int = 5006, *, ready=None,
          show_url=print):
    """Serve the explorer until interrupted; every page load gets its own session.

    Parameters
    ----------
    models : dict of str -> LinearModel, optional
        Extra models (user models from the command line) offered after the book's.
    params, header : Parameters, dict, optional
        A dimensional set and its file header (``load_parameters``).
    host : str
        Address to bind; anything but loopback warns (every computer that reaches the port can use the app).
    port : int
        TCP port (0: a free one).
    ready : callable, optional
        Called with the URL once the server listens (tests).
    show_url : callable
        Called with the URL line (default ``print``).
    """
    pn = _panel()
    import warnings

    from shimmy_sym.app.view import Explorer, book_models
    if not isinstance(port, int) or isinstance(port, bool) or not 0 <= port <= 65535:
        raise ValueError(f"--port must be an integer in 0-65535, got {port!r}")
    if host not in LOOPBACK:
        warnings.warn(f"the explorer listens on {host}: every computer that reaches this address can use it "
                      "(the default 127.0.0.1 is reachable from this machine only)", UserWarning, stacklevel=2)
    extra = dict(models or {})
    if params is not None:
        Explorer(dict(extra), params=params, header=header)        # refuses a bad set before serving

    from shimmy_sym.app import session
    warm = session.default_configuration(book_models()["trailing_wheel, straight tangent (6.2)"])
    session.render_chart(warm, session.compute(warm))      # the first page then draws without matplotlib's start-up

    def page():
        return Explorer({**book_models(), **extra}, params=params, header=header).servable()

    if port == 0:
        import socket
        with socket.socket(socket.AF_INET6 if ":" in host else socket.AF_INET) as sock:
            sock.bind((host, 0))
            port = sock.getsockname()[1]
    origin = ["*"] if host not in LOOPBACK else [f"{h}:{port}" for h in ("localhost", "127.0.0.1")]
    server = pn.serve({"/": page}, port=port, address=host, websocket_origin=origin, show=False, start=False,
                      title="shimmy_sym explorer", verbose=False)
    url = f"http://{'127.0.0.1' if host in LOOPBACK else host}:{port}/"
    show_url(url)
    if ready is not None:
        ready(url)
    server.start()
    try:
        server.io_loop.start()
    finally:
        server.stop()
