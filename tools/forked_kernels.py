"""Kernels forked from a process that has already imported flexwing (for ``execute_book.py``).

Every chapter runs in a fresh kernel, as Jupyter Book runs it. A fresh kernel spends about three
seconds before the chapter's first line does anything: it starts Python, imports ipykernel, then
imports flexwing with numpy, scipy, sympy, pandas, matplotlib and numba, and loads the compiled
models from numba's disk cache. Fourteen chapters pay that fourteen times.

Here the executing process imports all that once (:func:`preload`), and each kernel is a
``fork`` of it: a new process, with nothing of any other chapter in it (the parent never runs a
chapter's code), that starts ipykernel on the connection file jupyter_client prepared. To the
notebook client it is an ordinary local kernel (:class:`ForkedKernelManager` differs from
jupyter_client's only in how the process is made), so outputs, errors and timeouts are handled
as before. matplotlib is imported with the backend the kernel would give it (inline), so figures
are captured as they are in a normal kernel.

Linux and macOS only (``os.fork``); :func:`available` says whether it can be used.
"""

from __future__ import annotations

import os
import signal
import sys

from jupyter_client.manager import AsyncKernelManager
from jupyter_client.provisioning.local_provisioner import LocalProvisioner

INLINE = "module://matplotlib_inline.backend_inline"  # what ipykernel sets when unset


def available() -> bool:
    return hasattr(os, "fork") and sys.platform != "win32"


def preload() -> None:
    """Import what the chapters import, as a kernel would (inline matplotlib backend), and load
    the compiled models, in the process the kernels are forked from."""
    os.environ.setdefault("MPLBACKEND", INLINE)
    import ipykernel.kernelapp  # noqa: F401
    import matplotlib.pyplot  # noqa: F401

    import flexwing.present.book  # noqa: F401
    import flexwing.present.figures  # noqa: F401
    import flexwing.studies.paper  # noqa: F401
    from flexwing import models

    models.warm_up()


class _ForkedProcess:
    """The part of ``subprocess.Popen`` that jupyter_client's local provisioner uses."""

    stdin = stdout = stderr = None

    def __init__(self, pid: int):
        self.pid = pid
        self.returncode: int | None = None

    def poll(self):
        if self.returncode is None:
            pid, status = os.waitpid(self.pid, os.WNOHANG)
            if pid:
                self.returncode = os.waitstatus_to_exitcode(status)
        return self.returncode

    def wait(self, timeout=None):
        if self.returncode is None:
            _, status = os.waitpid(self.pid, 0)
            self.returncode = os.waitstatus_to_exitcode(status)
        return self.returncode

    def send_signal(self, signum):
        if self.returncode is None:
            os.kill(self.pid, signum)

    def kill(self):
        self.send_signal(signal.SIGKILL)

    def terminate(self):
        self.send_signal(signal.SIGTERM)


def _run_kernel(argv: list[str], cwd: str | None, env: dict | None) -> None:
    """In the forked child: become a kernel process, as ``python -m ipykernel_launcher`` would."""
    import asyncio

    os.setsid()  # its own process group, as jupyter_client starts kernels
    fd = os.open(os.devnull, os.O_RDONLY)
    os.dup2(fd, 0)
    if env is not None:
        os.environ.clear()
        os.environ.update(env)
    if cwd:
        os.chdir(cwd)
    sys.argv = ["ipykernel_launcher", *argv]
    # the parent was inside its own event loop when it forked: start from none
    asyncio.events._set_running_loop(None)
    asyncio.set_event_loop(asyncio.new_event_loop())
    from ipykernel.kernelapp import IPKernelApp

    # the parent to watch, as a kernel started by jupyter_client does (JPY_PARENT_PID): the
    # kernel ends when the executing process does
    app = IPKernelApp.instance(parent_handle=int(os.environ.get("JPY_PARENT_PID") or os.getppid()))
    app.initialize(argv)
    app.start()


class ForkedProvisioner(LocalProvisioner):
    """jupyter_client's local provisioner, with the kernel made by ``fork`` instead of
    ``Popen(python -m ipykernel_launcher ...)``."""

    async def launch_kernel(self, cmd, **kwargs):
        i = cmd.index("ipykernel_launcher") if "ipykernel_launcher" in cmd else None
        if i is None:  # not an ipykernel command line: start it the usual way
            return await super().launch_kernel(cmd, **kwargs)
        argv = list(cmd[i + 1:])
        sys.stdout.flush()
        sys.stderr.flush()
        pid = os.fork()
        if pid == 0:  # the kernel
            code = 0
            try:
                _run_kernel(argv, kwargs.get("cwd"), kwargs.get("env"))
            except BaseException:  # noqa: BLE001 - report and leave, never return to the parent's code
                import traceback

                traceback.print_exc()
                code = 1
            finally:
                os._exit(code)
        self.process = _ForkedProcess(pid)
        self.pid = self.pgid = pid
        self.cwd = kwargs.get("cwd")
        return self.connection_info


class ForkedKernelManager(AsyncKernelManager):
    """An ``AsyncKernelManager`` whose kernels are forked (:class:`ForkedProvisioner`)."""

    async def _async_pre_start_kernel(self, **kw):
        if self.provisioner is None:
            import uuid

            self.kernel_id = self.kernel_id or kw.pop("kernel_id", str(uuid.uuid4()))
            self.provisioner = ForkedProvisioner(kernel_id=self.kernel_id,
                                                 kernel_spec=self.kernel_spec, parent=self)
        return await super()._async_pre_start_kernel(**kw)
