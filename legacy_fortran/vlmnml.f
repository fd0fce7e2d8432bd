C     VLMNML.F -- RUN-TIME INPUT FOR THE NAMELIST BUILD VLMFIG-LEGACY.
C     USAGE:  vlmfig-legacy CASE.nml [RESULT-FILE]
C     THE CASE FILE HOLDS TWO GROUPS, &PANEL (THE VARIABLES OF
C     PANEL.FOR) AND &DATA (THE VARIABLES OF DATA.FOR, SAME NAMES;
C     ANGLES IN DEGREES: ALPHA, DI, SWEEP = LE SWEEP, TWEEP, FANG,
C     FLASWE, DELLE, TFANG, TFLSWE, DELTE), PLUS TWO EXTENSIONS:
C       NCMAX   ITERATION CAP OF ZWAKEIN (DEFAULT 19 AS PRINTED; 2 OR
C               LESS STOPS AFTER THE FLAT-WAKE PASS, AS FOR FIG. 3.12)
C       F77LIT  .TRUE.: ROUND EVERY REAL INPUT THROUGH DEFAULT REAL
C               FIRST, AS DATA.FOR'S LITERALS (.1, .88, -.10 ...) ARE;
C               THE LISTED CASE WITH F77LIT GIVES THE LISTED BUILD'S
C               RESULTS TO THE BIT.  DEFAULT .FALSE. (DOUBLE INPUTS).
C     EVERY LIMIT OF BLOK.FOR'S ARRAYS IS CHECKED HERE, BEFORE ANY
C     COMPUTATION; A CASE BEYOND THEM STOPS WITH EXIT CODE 2.
C
      SUBROUTINE NMLPAN
      IMPLICIT DOUBLE PRECISION (A-H,O-Z)
      INCLUDE 'BLOK.FOR'
      CHARACTER*512 RESFIL
      COMMON /VLMFXC/ RESFIL
      CHARACTER*512 CASFIL
      COMMON /VLMNMF/ CASFIL
      CHARACTER*256 MSG
      NAMELIST /PANEL/ NCHORD,NSPAN,NWAKE,WAKDEL
      NARG=COMMAND_ARGUMENT_COUNT()
      IF (NARG .LT. 1 .OR. NARG .GT. 2) THEN
        WRITE(0,'(A)') 'usage: vlmfig-legacy CASE.nml [RESULT-FILE]'
        ERROR STOP 2
      END IF
      CALL GET_COMMAND_ARGUMENT(1,CASFIL)
      IF (NARG .EQ. 2) CALL GET_COMMAND_ARGUMENT(2,RESFIL)
      NCHORD=-1
      NSPAN=-1
      NWAKE=-1
      WAKDEL=-1.0D0
      OPEN(UNIT=11,FILE=TRIM(CASFIL),STATUS='OLD',ACTION='READ',
     1 IOSTAT=IOS,IOMSG=MSG)
      IF (IOS .NE. 0) THEN
        WRITE(0,'(A)') 'vlmfig-legacy: cannot open case file '//
     1   TRIM(CASFIL)//': '//TRIM(MSG)
        ERROR STOP 2
      END IF
      READ(11,NML=PANEL,IOSTAT=IOS,IOMSG=MSG)
      IF (IOS .NE. 0) THEN
        WRITE(0,'(A)') 'vlmfig-legacy: group &PANEL of '//
     1   TRIM(CASFIL)//': '//TRIM(MSG)
        ERROR STOP 2
      END IF
      CALL LIMIT('NCHORD',NCHORD,1,10,'XCP(10,10) IN BLOK.FOR')
      CALL LIMIT('NSPAN',NSPAN,1,9,'COSUMX(20,10): NSPAN+1 LINES')
      CALL LIMIT('NWAKE',NWAKE,1,19,'XWVLLF(20,10): NWAKE+1 NODES')
      IF (.NOT. (WAKDEL .GT. 0.0D0 .AND. WAKDEL .LE. HUGE(WAKDEL)))
     1 THEN
        WRITE(0,'(A,ES12.4,A)') 'vlmfig-legacy: WAKDEL = ',WAKDEL,
     1   ' must be finite and > 0 (wake node spacing)'
        ERROR STOP 2
      END IF
      RETURN
      END
C
      SUBROUTINE NMLDAT
      IMPLICIT DOUBLE PRECISION (A-H,O-Z)
      INCLUDE 'BLOK.FOR'
      COMMON /VLMFIX/ NCMAX
      CHARACTER*512 CASFIL
      COMMON /VLMNMF/ CASFIL
      CHARACTER*256 MSG
      LOGICAL F77LIT
      NAMELIST /DATA/ ALPHA,IGE,HOVB,DI,CO,CT,CN,CBAR,CMOM,
     1 LEEDS,SWEEP,CRAN,NTREDS,TWEEP,TRCRA,SPOCK,
     2 NLEFL,ILIGN,FANG,FLASWE,FLINX,FLINY,FOUTX,FOUTY,IDFLECT,DELLE,
     3 NUMEDGL,NTEFL,ILINTI,ILINTO,TFANG,TFLSWE,TFINX,TFINY,TOUTX,
     4 TOUTY,ITEFLEC,DELTE,NCMAX,F77LIT
      F77LIT=.FALSE.
      ALPHA=0.0D0
      IGE=2
      CO(1)=1.0D0
      CBAR=1.0D0
      LEEDS=1
      NTREDS=1
      REWIND(11)
      READ(11,NML=DATA,IOSTAT=IOS,IOMSG=MSG)
      IF (IOS .NE. 0) THEN
        WRITE(0,'(A)') 'vlmfig-legacy: group &DATA of '//
     1   TRIM(CASFIL)//': '//TRIM(MSG)
        ERROR STOP 2
      END IF
      CLOSE(11)
      IF (IGE .NE. 2 .AND. IGE .NE. 4) THEN
        WRITE(0,'(A,I0,A)') 'vlmfig-legacy: IGE = ',IGE,
     1   ' must be 2 (free air) or 4 (ground images)'
        ERROR STOP 2
      END IF
      CALL LIMIT('LEEDS',LEEDS,1,10,'SWEEP(10), CRAN(9) IN BLOK.FOR')
      CALL LIMIT('NTREDS',NTREDS,1,10,'TWEEP(10), TRCRA(9)')
      CALL LIMIT('NLEFL',NLEFL,0,9,'FLINX(10): FLAPLE READS JA+1')
      CALL LIMIT('NTEFL',NTEFL,0,10,'TFINX(10) IN BLOK.FOR')
      IF (DABS(CO(1)-1.0D0) .GT. 0.0D0) THEN
        WRITE(0,'(A,ES12.4,A)') 'vlmfig-legacy: CO(1) = ',CO(1),
     1   ' must be 1 (GEOM and BIGSUB assume the root TE at x = 1)'
        ERROR STOP 2
      END IF
      IF (.NOT. (DABS(ALPHA) .GT. 0.0D0 .AND. DABS(ALPHA) .LT. 90.D0))
     1 THEN
        WRITE(0,'(A,ES12.4,A)') 'vlmfig-legacy: ALPHA = ',ALPHA,
     1   ' deg must satisfy 0 < |ALPHA| < 90 (GEOM and WLIFT divide'
     2   //' by SIN(ALPHA))'
        ERROR STOP 2
      END IF
      IF (IGE .EQ. 4 .AND. .NOT. (HOVB .GT. 0.0D0)) THEN
        WRITE(0,'(A,ES12.4,A)') 'vlmfig-legacy: HOVB = ',HOVB,
     1   ' must be > 0 with IGE = 4'
        ERROR STOP 2
      END IF
      IF (F77LIT) THEN
        ALPHA=DBLE(REAL(ALPHA))
        HOVB=DBLE(REAL(HOVB))
        DI=DBLE(REAL(DI))
        CT=DBLE(REAL(CT))
        CN=DBLE(REAL(CN))
        CBAR=DBLE(REAL(CBAR))
        CMOM=DBLE(REAL(CMOM))
        SPOCK=DBLE(REAL(SPOCK))
        WAKDEL=DBLE(REAL(WAKDEL))
      END IF
C     DEGREES TO RADIANS, AS DATA.FOR WRITES IT: (PI/180.)*VALUE, AND
C     SWEEP(J)=(PI/180.)*(90.0-LAMBDA); ONLY THE ENTRIES IN USE ARE
C     TOUCHED, THE OTHERS STAY ZERO AS IN THE LISTED BUILD
      ALPHA=(PI/180.)*ALPHA
      DI=(PI/180.)*DI
      DO 10 J=1,LEEDS
      IF (F77LIT) THEN
        SWEEP(J)=(PI/180.)*(90.0-REAL(SWEEP(J)))
      ELSE
        SWEEP(J)=(PI/180.)*(90.0D0-SWEEP(J))
      END IF
      IF (J .LT. LEEDS .AND. F77LIT) CRAN(J)=DBLE(REAL(CRAN(J)))
   10 CONTINUE
      DO 20 J=1,NTREDS
      IF (F77LIT) TWEEP(J)=DBLE(REAL(TWEEP(J)))
      TWEEP(J)=(PI/180.)*TWEEP(J)
      IF (J .LT. NTREDS .AND. F77LIT) TRCRA(J)=DBLE(REAL(TRCRA(J)))
   20 CONTINUE
      DO 30 J=1,NLEFL
      IF (F77LIT) THEN
        FANG(J)=DBLE(REAL(FANG(J)))
        FLASWE(J)=DBLE(REAL(FLASWE(J)))
        FLINX(J)=DBLE(REAL(FLINX(J)))
        FLINY(J)=DBLE(REAL(FLINY(J)))
        FOUTX(J)=DBLE(REAL(FOUTX(J)))
        FOUTY(J)=DBLE(REAL(FOUTY(J)))
        DELLE(J)=DBLE(REAL(DELLE(J)))
      END IF
      FANG(J)=(PI/180.)*FANG(J)
      FLASWE(J)=(PI/180.)*FLASWE(J)
      DELLE(J)=(PI/180.)*DELLE(J)
   30 CONTINUE
      DO 40 J=1,NTEFL
      IF (F77LIT) THEN
        TFANG(J)=DBLE(REAL(TFANG(J)))
        TFLSWE(J)=DBLE(REAL(TFLSWE(J)))
        TFINX(J)=DBLE(REAL(TFINX(J)))
        TFINY(J)=DBLE(REAL(TFINY(J)))
        TOUTX(J)=DBLE(REAL(TOUTX(J)))
        TOUTY(J)=DBLE(REAL(TOUTY(J)))
        DELTE(J)=DBLE(REAL(DELTE(J)))
      END IF
      TFANG(J)=(PI/180.)*TFANG(J)
      TFLSWE(J)=(PI/180.)*TFLSWE(J)
      DELTE(J)=(PI/180.)*DELTE(J)
   40 CONTINUE
      CALL NMLCHK
      RETURN
      END
C
C     NMLCHK -- WHAT THE RESTORED ROUTINES TAKE FOR GRANTED, CHECKED ON
C     THE CONVERTED INPUT (RADIANS) BEFORE ANY COMPUTATION, EXIT CODE 2
C     WITH THE NAME, THE VALUE AND THE RULE (ISSUE 26; EACH REFUSAL IS
C     A ROW OF REPORTS/ROBUSTNESS.MD).  THE SEMI-SPAN IS GEOM'S
C     (BCROP/2 = (CO(LEEDS)+CN-CT)*TAN(SWEEP(LEEDS)), CO(I+1) FROM THE
C     CRANKS), COMPUTED HERE ON COPIES: GEOM ITSELF IS UNCHANGED.
      SUBROUTINE NMLCHK
      IMPLICIT DOUBLE PRECISION (A-H,O-Z)
      INCLUDE 'BLOK.FOR'
      DOUBLE PRECISION COJ
      CALL RANGE('CBAR',CBAR,0.0D0,.FALSE.,HUGE(CBAR),.TRUE.,
     1 'must be finite and > 0 (reference chord: CM divides by it)')
      CALL RANGE('DI',DI*180.D0/PI,-90.D0,.FALSE.,90.D0,.FALSE.,
     1 'deg must be within (-90, 90) (GEOM divides by COS(DI))')
      CALL RANGE('CT',CT,0.0D0,.TRUE.,HUGE(CT),.TRUE.,
     1 'must be finite and >= 0 (tip chord, root chords)')
      CALL RANGE('CN',CN,0.0D0,.TRUE.,HUGE(CN),.TRUE.,
     1 'must be finite and >= 0 (notch chord, root chords)')
      CALL RANGE('CMOM',CMOM,-HUGE(CMOM),.TRUE.,HUGE(CMOM),.TRUE.,
     1 'must be finite (moment reference x)')
      DO 50 J=1,LEEDS
      IF (.NOT. (SWEEP(J) .GT. 0.0D0 .AND. SWEEP(J) .LT. PI/2.0D0))
     1 THEN
        WRITE(0,'(A,I0,A,ES12.4,A)') 'vlmfig-legacy: SWEEP(',J,') = ',
     1   90.D0-SWEEP(J)*180.D0/PI,
     2   ' deg must be within (0, 90) (GEOM divides by TAN of it)'
        ERROR STOP 2
      END IF
   50 CONTINUE
      COJ=CO(1)
      DO 60 J=1,LEEDS-1
      IF (.NOT. (CRAN(J) .GT. 0.0D0 .AND. CRAN(J) .LE. HUGE(COJ)) .OR.
     1 (J .GT. 1 .AND. .NOT. (CRAN(J) .GT. CRAN(MAX(J-1,1))))) THEN
        WRITE(0,'(A,I0,A,ES12.4,A,I0,A)') 'vlmfig-legacy: CRAN(',J,
     1   ') = ',CRAN(J),' must be > 0 and increasing: LEEDS = ',
     2   LEEDS,' segments need LEEDS-1 crank stations'
        ERROR STOP 2
      END IF
      COJ=COJ-(1.0D0/DTAN(SWEEP(J))-1.0D0/DTAN(SWEEP(J+1)))*CRAN(J)
   60 CONTINUE
      SEMI=(COJ+CN-CT)*DTAN(SWEEP(LEEDS))
      IF (.NOT. (SEMI .GT. 0.0D0 .AND. SEMI .LE. HUGE(SEMI))) THEN
        WRITE(0,'(A,ES12.4,A,ES12.4,A)') 'vlmfig-legacy: CT = ',CT,
     1   ' leaves no wing: semi-span (CO(LEEDS)+CN-CT)*TAN(SWEEP) = ',
     2   SEMI,' must be > 0'
        ERROR STOP 2
      END IF
      DO 65 J=1,LEEDS-1
      IF (.NOT. (CRAN(J) .LT. SEMI)) THEN
        WRITE(0,'(A,I0,A,ES12.4,A,ES12.4,A)') 'vlmfig-legacy: CRAN(',
     1   J,') = ',CRAN(J),' must lie inboard of the tip (semi-span ',
     2   SEMI,')'
        ERROR STOP 2
      END IF
   65 CONTINUE
      IF (NLEFL .GE. 1) THEN
        CALL IRANGE('NUMEDGL',0,NUMEDGL,1,NLEFL,
     1   'the LE flap with the outermost edge, 1..NLEFL')
        CALL IRANGE('ILIGN',0,ILIGN,0,1,'a flag')
      END IF
      DO 70 J=1,NLEFL
      CALL IRANGE('IDFLECT',J,IDFLECT(J),0,1,'a flag')
      CALL SPANY('FLINY',J,FLINY(J),'FOUTY',FOUTY(J),SEMI)
   70 CONTINUE
      DO 80 J=1,NTEFL
      CALL IRANGE('ITEFLEC',J,ITEFLEC(J),0,1,'a flag')
      CALL IRANGE('ILINTI',J,ILINTI(J),0,1,'a flag')
      CALL IRANGE('ILINTO',J,ILINTO(J),0,1,'a flag')
      CALL SPANY('TFINY',J,TFINY(J),'TOUTY',TOUTY(J),SEMI)
   80 CONTINUE
      RETURN
      END
C
C     RANGE -- VAL WITHIN LO..HI (EACH END INCLUDED OR NOT); NAN AND
C     INFINITY ARE OUTSIDE EVERY RANGE.  RULE SAYS IT IN WORDS.
      SUBROUTINE RANGE(NAME,VAL,LO,LOIN,HI,HIIN,RULE)
      CHARACTER*(*) NAME,RULE
      DOUBLE PRECISION VAL,LO,HI
      LOGICAL LOIN,HIIN,OK
      OK=VAL .LE. HUGE(VAL) .AND. VAL .GE. -HUGE(VAL)
      IF (OK .AND. LOIN) OK=VAL .GE. LO
      IF (OK .AND. .NOT. LOIN) OK=VAL .GT. LO
      IF (OK .AND. HIIN) OK=VAL .LE. HI
      IF (OK .AND. .NOT. HIIN) OK=VAL .LT. HI
      IF (.NOT. OK) THEN
        WRITE(0,'(A,A,A,ES12.4,A,A)') 'vlmfig-legacy: ',NAME,' = ',
     1   VAL,' ',RULE
        ERROR STOP 2
      END IF
      RETURN
      END
C
C     IRANGE -- AN INTEGER (ELEMENT J OF AN ARRAY WHEN J > 0) WITHIN
C     LO..HI; THE RESTORED ROUTINES TEST THE FLAGS WITH .EQ. 1 AND TAKE
C     ANY OTHER VALUE AS 0, SO 0 AND 1 ARE THE ONLY MEANINGS.
      SUBROUTINE IRANGE(NAME,J,IVAL,LO,HI,WHAT)
      CHARACTER*(*) NAME,WHAT
      INTEGER J,IVAL,LO,HI
      CHARACTER*24 IDX
      IDX=''
      IF (J .GT. 0) WRITE(IDX,'(A,I0,A)') '(',J,')'
      IF (IVAL .LT. LO .OR. IVAL .GT. HI) THEN
        WRITE(0,'(A,A,A,A,I0,A,I0,A,I0,A,A,A)') 'vlmfig-legacy: ',
     1   NAME,TRIM(IDX),' = ',IVAL,' must be within ',LO,'..',HI,
     2   ' (',WHAT,')'
        ERROR STOP 2
      END IF
      RETURN
      END
C
C     SPANY -- A FLAP'S INBOARD AND OUTBOARD Y: 0 <= YIN < YOUT <= SEMI
C     (1E-6 ROOT CHORDS OF ROUND-OFF ALLOWED AT THE TIP).
      SUBROUTINE SPANY(NIN,J,YIN,NOUT,YOUT,SEMI)
      CHARACTER*(*) NIN,NOUT
      DOUBLE PRECISION YIN,YOUT,SEMI
      IF (.NOT. (YIN .GE. 0.0D0 .AND. YOUT .GT. YIN .AND.
     1 YOUT .LE. SEMI+1.0D-6)) THEN
        WRITE(0,'(A,A,A,I0,A,ES12.4,A,A,A,I0,A,ES12.4,A,ES12.4,A)')
     1   'vlmfig-legacy: ',NIN,'(',J,') = ',YIN,', ',NOUT,'(',J,
     2   ') = ',YOUT,': need 0 <= inboard y < outboard y <= semi-span ',
     3   SEMI,' (a flap on the wing)'
        ERROR STOP 2
      END IF
      RETURN
      END
C
      SUBROUTINE LIMIT(NAME,IVAL,LO,HI,WHY)
      CHARACTER*(*) NAME,WHY
      INTEGER IVAL,LO,HI
      IF (IVAL .LT. LO .OR. IVAL .GT. HI) THEN
        WRITE(0,'(A,A,A,I0,A,I0,A,I0,A,A,A)') 'vlmfig-legacy: ',NAME,
     1   ' = ',IVAL,' is outside ',LO,'..',HI,
     2   ' (the 1990 array limit: ',WHY,')'
        ERROR STOP 2
      END IF
      RETURN
      END
