! respect: Fortran 2008 interfaces to the C ABI (include/respect.h) through
! iso_c_binding. Status codes are the integer(c_int) constants below.
!
! Layouts: a C array [n1][n2] (row-major) is the Fortran array a(n2, n1)
! (column-major), e.g. Planck out(nwave, nlayers). Lengths are integer(c_size_t),
! passed by value. Outputs are intent(inout): on error they are left untouched.
module respect
  use, intrinsic :: iso_c_binding, only: c_int, c_int32_t, c_size_t, c_double, c_ptr, &
                                         c_char, c_null_char, c_f_pointer, c_associated
  implicit none
  private

  integer(c_int), parameter, public :: RESPECT_OK = 0
  integer(c_int), parameter, public :: RESPECT_ERR_NULL_POINTER = 1
  integer(c_int), parameter, public :: RESPECT_ERR_BAD_LENGTH = 2
  integer(c_int), parameter, public :: RESPECT_ERR_NON_FINITE = 3
  integer(c_int), parameter, public :: RESPECT_ERR_DOMAIN = 4
  integer(c_int), parameter, public :: RESPECT_ERR_NULLSPACE = 5
  integer(c_int), parameter, public :: RESPECT_ERR_SINGULAR = 6
  integer(c_int), parameter, public :: RESPECT_ERR_PANIC = 7
  integer(c_int), parameter, public :: RESPECT_ERR_NOT_MONOTONIC = 8
  integer(c_int), parameter, public :: RESPECT_ERR_NOT_PSD = 9
  integer(c_int), parameter, public :: RESPECT_ERR_BAD_OPTION = 10
  integer(c_int), parameter, public :: RESPECT_ERR_MISALIGNED = 11
  integer(c_int), parameter, public :: RESPECT_ERR_OVERLAP = 12

  public :: respect_status_message, respect_version, respect_message
  public :: respect_expn, respect_expn_array, respect_planck_wn, respect_planck_wn_2d
  public :: respect_disk_weights, respect_disk_flux_nodes

  interface
    function respect_status_message(status) bind(C, name="respect_status_message") result(msg)
      import :: c_int32_t, c_ptr
      integer(c_int32_t), value :: status
      type(c_ptr) :: msg
    end function respect_status_message

    function respect_version() bind(C, name="respect_version") result(v)
      import :: c_ptr
      type(c_ptr) :: v
    end function respect_version

    function respect_expn(n, x) bind(C, name="respect_expn") result(r)
      import :: c_int32_t, c_double
      integer(c_int32_t), value :: n
      real(c_double), value :: x
      real(c_double) :: r
    end function respect_expn

    function respect_expn_array(n, x, len, out) bind(C, name="respect_expn_array") result(s)
      import :: c_int, c_int32_t, c_size_t, c_double
      integer(c_int32_t), value :: n
      real(c_double), intent(in) :: x(*)
      integer(c_size_t), value :: len
      real(c_double), intent(inout) :: out(*)
      integer(c_int) :: s
    end function respect_expn_array

    function respect_planck_wn(wn, temp) bind(C, name="respect_planck_wn") result(r)
      import :: c_double
      real(c_double), value :: wn, temp
      real(c_double) :: r
    end function respect_planck_wn

    function respect_planck_wn_2d(wn, nwave, temp, nlayers, out) &
        bind(C, name="respect_planck_wn_2d") result(s)
      import :: c_int, c_size_t, c_double
      real(c_double), intent(in) :: wn(*)
      integer(c_size_t), value :: nwave
      real(c_double), intent(in) :: temp(*)
      integer(c_size_t), value :: nlayers
      real(c_double), intent(inout) :: out(*)
      integer(c_int) :: s
    end function respect_planck_wn_2d

    function respect_disk_weights(nlat, nlon, nslice, nodes, nnode, phase, nphase, out) &
        bind(C, name="respect_disk_weights") result(s)
      import :: c_int, c_size_t, c_double
      integer(c_size_t), value :: nlat, nlon, nslice
      real(c_double), intent(in) :: nodes(*)
      integer(c_size_t), value :: nnode
      real(c_double), intent(in) :: phase(*)
      integer(c_size_t), value :: nphase
      real(c_double), intent(inout) :: out(*)
      integer(c_int) :: s
    end function respect_disk_weights

    function respect_disk_flux_nodes(nlat, nlon, nslice, nodes, nnode, inodes, nwave, phase, nphase, out) &
        bind(C, name="respect_disk_flux_nodes") result(s)
      import :: c_int, c_size_t, c_double
      integer(c_size_t), value :: nlat, nlon, nslice
      real(c_double), intent(in) :: nodes(*)
      integer(c_size_t), value :: nnode
      real(c_double), intent(in) :: inodes(*)
      integer(c_size_t), value :: nwave
      real(c_double), intent(in) :: phase(*)
      integer(c_size_t), value :: nphase
      real(c_double), intent(inout) :: out(*)
      integer(c_int) :: s
    end function respect_disk_flux_nodes
  end interface

contains

  !> The message of a status code as a Fortran string.
  function respect_message(status) result(msg)
    integer(c_int), intent(in) :: status
    character(len=:), allocatable :: msg
    type(c_ptr) :: p
    character(kind=c_char), pointer :: chars(:)
    integer :: n
    p = respect_status_message(int(status, c_int32_t))
    if (.not. c_associated(p)) then
      msg = ""
      return
    end if
    call c_f_pointer(p, chars, [200])
    n = 0
    do while (n < 200)
      if (chars(n + 1) == c_null_char) exit
      n = n + 1
    end do
    allocate(character(len=n) :: msg)
    msg = transfer(chars(1:n), msg)
  end function respect_message

end module respect
