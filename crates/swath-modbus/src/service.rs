//! The Modbus service: each request answered from the shared [`Registers`] under one lock.
//! Function 3 reads, 6 and 16 write (the `ack` registers only); every other function code is an
//! illegal-function exception.

use std::future::{ready, Ready};
use std::sync::{Arc, Mutex, PoisonError};

use tokio_modbus::{ExceptionCode, Request, Response};

use crate::registers::Registers;

/// The registers shared by the server's connections and the file watcher.
pub type Shared = Arc<Mutex<Registers>>;

/// One connection's service (all share one [`Shared`]).
#[derive(Debug, Clone)]
pub struct RegisterService {
    registers: Shared,
}

impl RegisterService {
    /// A service over `registers`.
    pub fn new(registers: Shared) -> RegisterService {
        RegisterService { registers }
    }

    /// The answer to one request: a response, or the exception code sent back.
    pub fn answer(&self, request: Request<'_>) -> Result<Response, ExceptionCode> {
        let mut registers = self.registers.lock().unwrap_or_else(PoisonError::into_inner);
        match request {
            Request::ReadHoldingRegisters(address, quantity) => registers.read(address, quantity).map(Response::ReadHoldingRegisters),
            Request::WriteSingleRegister(address, value) => {
                registers.write(address, &[value]).map(|()| Response::WriteSingleRegister(address, value))
            }
            Request::WriteMultipleRegisters(address, values) => {
                let quantity = u16::try_from(values.len()).map_err(|_| ExceptionCode::IllegalDataValue)?;
                registers.write(address, &values).map(|()| Response::WriteMultipleRegisters(address, quantity))
            }
            _ => Err(ExceptionCode::IllegalFunction),
        }
    }
}

impl tokio_modbus::server::Service for RegisterService {
    type Request = Request<'static>;
    type Response = Response;
    type Exception = ExceptionCode;
    type Future = Ready<Result<Response, ExceptionCode>>;

    fn call(&self, request: Self::Request) -> Self::Future {
        ready(self.answer(request))
    }
}

#[cfg(test)]
mod tests {
    use std::borrow::Cow;

    use super::*;

    #[test]
    fn other_functions_are_illegal() {
        let service = RegisterService::new(Arc::new(Mutex::new(Registers::new(3))));
        assert_eq!(service.answer(Request::ReadInputRegisters(0, 1)), Err(ExceptionCode::IllegalFunction));
        assert_eq!(service.answer(Request::ReadCoils(0, 1)), Err(ExceptionCode::IllegalFunction));
        assert_eq!(service.answer(Request::Custom(0x41, Cow::Borrowed(&[1, 2]))), Err(ExceptionCode::IllegalFunction));
        assert_eq!(service.answer(Request::ReadHoldingRegisters(7, 1)), Ok(Response::ReadHoldingRegisters(vec![3])));
        assert_eq!(service.answer(Request::WriteSingleRegister(9, 0)), Ok(Response::WriteSingleRegister(9, 0)));
    }
}
