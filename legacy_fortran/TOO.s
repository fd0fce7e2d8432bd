	.file	"TOO.FOR"
	.text
	.globl	wlift_
	.type	wlift_, @function
wlift_:
.LFB0:
	.cfi_startproc
	pushq	%rbp
	.cfi_def_cfa_offset 16
	.cfi_offset 6, -16
	movq	%rsp, %rbp
	.cfi_def_cfa_register 6
	pushq	%r12
	pushq	%rbx
	subq	$48, %rsp
	.cfi_offset 12, -24
	.cfi_offset 3, -32
	pxor	%xmm0, %xmm0
	movsd	%xmm0, 345536+__BLNK__(%rip)
	pxor	%xmm0, %xmm0
	movsd	%xmm0, 353432+__BLNK__(%rip)
	movl	$0, -36(%rbp)
	movl	__BLNK__(%rip), %ebx
	movl	$1, -28(%rbp)
.L5:
	cmpl	%ebx, -28(%rbp)
	setg	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L7
	pxor	%xmm0, %xmm0
	movsd	%xmm0, -24(%rbp)
	movl	4+__BLNK__(%rip), %r12d
	movl	$1, -32(%rbp)
.L4:
	cmpl	%r12d, -32(%rbp)
	setg	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L8
	addl	$1, -36(%rbp)
	movl	-36(%rbp), %eax
	cltq
	leaq	-1(%rax), %rsi
	movl	-28(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-32(%rbp), %eax
	cltq
	addq	%rdx, %rax
	leaq	-11(%rax), %rcx
	leaq	42892(%rsi), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	leaq	32778(%rcx), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	-28(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-32(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$32778, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm2
	movsd	%xmm2, -56(%rbp)
	movq	345544+__BLNK__(%rip), %rax
	movq	%rax, %xmm0
	call	cos@PLT
	mulsd	-56(%rbp), %xmm0
	movsd	%xmm0, -56(%rbp)
	movq	345544+__BLNK__(%rip), %rax
	movq	%rax, %xmm0
	call	cos@PLT
	movsd	-56(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movsd	345536+__BLNK__(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, 345536+__BLNK__(%rip)
	movl	-28(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-32(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$32778, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	-24(%rbp), %xmm1
	addsd	%xmm1, %xmm0
	movsd	%xmm0, -24(%rbp)
	addl	$1, -32(%rbp)
	jmp	.L4
.L8:
	nop
	movsd	345568+__BLNK__(%rip), %xmm0
	mulsd	-24(%rbp), %xmm0
	movsd	%xmm0, -56(%rbp)
	movq	345544+__BLNK__(%rip), %rax
	movq	%rax, %xmm0
	call	sin@PLT
	movq	%xmm0, %rax
	movq	%rax, %xmm1
	movl	-28(%rbp), %eax
	cltq
	subq	$1, %rax
	movsd	-56(%rbp), %xmm0
	divsd	%xmm1, %xmm0
	addq	$44182, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	-28(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$44182, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movsd	353432+__BLNK__(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, 353432+__BLNK__(%rip)
	addl	$1, -28(%rbp)
	jmp	.L5
.L7:
	nop
	movsd	345536+__BLNK__(%rip), %xmm1
	movsd	345568+__BLNK__(%rip), %xmm0
	mulsd	%xmm1, %xmm0
	movsd	%xmm0, 345536+__BLNK__(%rip)
	nop
	addq	$48, %rsp
	popq	%rbx
	popq	%r12
	popq	%rbp
	.cfi_def_cfa 7, 8
	ret
	.cfi_endproc
.LFE0:
	.size	wlift_, .-wlift_
	.globl	cndns2_
	.type	cndns2_, @function
cndns2_:
.LFB1:
	.cfi_startproc
	pushq	%rbp
	.cfi_def_cfa_offset 16
	.cfi_offset 6, -16
	movq	%rsp, %rbp
	.cfi_def_cfa_register 6
	pushq	%r13
	pushq	%r12
	pushq	%rbx
	subq	$24, %rsp
	.cfi_offset 13, -24
	.cfi_offset 12, -32
	.cfi_offset 3, -40
	movl	$0, -36(%rbp)
	movl	__BLNK__(%rip), %ebx
	movl	$1, -40(%rbp)
.L13:
	cmpl	%ebx, -40(%rbp)
	setg	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L15
	movl	4+__BLNK__(%rip), %r12d
	movl	$1, -44(%rbp)
.L12:
	cmpl	%r12d, -44(%rbp)
	setg	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L16
	addl	$1, -36(%rbp)
	movl	-40(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-44(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$44222, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movl	-36(%rbp), %edx
	movslq	%edx, %rdx
	leaq	-1(%rdx), %r13
	movq	%rax, %xmm0
	call	atan@PLT
	movq	%xmm0, %rax
	leaq	42992(%r13), %rdx
	leaq	0(,%rdx,8), %rcx
	leaq	__BLNK__(%rip), %rdx
	movq	%rax, (%rcx,%rdx)
	movl	-36(%rbp), %eax
	cltq
	leaq	-1(%rax), %rsi
	movl	-40(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-44(%rbp), %eax
	cltq
	addq	%rdx, %rax
	leaq	-11(%rax), %rcx
	leaq	42992(%rsi), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	leaq	43092(%rcx), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	addl	$1, -44(%rbp)
	jmp	.L12
.L16:
	nop
	addl	$1, -40(%rbp)
	jmp	.L13
.L15:
	nop
	nop
	addq	$24, %rsp
	popq	%rbx
	popq	%r12
	popq	%r13
	popq	%rbp
	.cfi_def_cfa 7, 8
	ret
	.cfi_endproc
.LFE1:
	.size	cndns2_, .-cndns2_
	.globl	cndns4_
	.type	cndns4_, @function
cndns4_:
.LFB2:
	.cfi_startproc
	pushq	%rbp
	.cfi_def_cfa_offset 16
	.cfi_offset 6, -16
	movq	%rsp, %rbp
	.cfi_def_cfa_register 6
	movl	$0, -16(%rbp)
	movl	-16(%rbp), %eax
	movl	%eax, -12(%rbp)
	movl	__BLNK__(%rip), %edi
	movl	$1, 247260+__BLNK__(%rip)
.L25:
	movl	247260+__BLNK__(%rip), %eax
	cmpl	%eax, %edi
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L27
	movl	4+__BLNK__(%rip), %r8d
	movl	$1, 263024+__BLNK__(%rip)
.L24:
	movl	263024+__BLNK__(%rip), %eax
	cmpl	%eax, %r8d
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L28
	addl	$1, -16(%rbp)
	movl	__BLNK__(%rip), %ecx
	movl	$1, -4(%rbp)
.L23:
	cmpl	%ecx, -4(%rbp)
	setg	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L29
	movl	4+__BLNK__(%rip), %esi
	movl	$1, -8(%rbp)
.L22:
	cmpl	%esi, -8(%rbp)
	setg	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L30
	addl	$1, -12(%rbp)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	imulq	$1000, %rax, %r9
	movl	263024+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	leaq	0(,%rax,4), %rdx
	addq	%rdx, %rax
	salq	$2, %rax
	addq	%rax, %r9
	movl	-4(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	leaq	(%r9,%rax), %rdx
	movl	-8(%rbp), %eax
	cltq
	addq	%rdx, %rax
	leaq	-1111(%rax), %r10
	movl	-16(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	leaq	0(,%rax,4), %rdx
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-12(%rbp), %eax
	cltq
	addq	%rdx, %rax
	leaq	-101(%rax), %r9
	leaq	7(%r10), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	leaq	0(,%r9,8), %rdx
	leaq	coefx2.11(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	imulq	$1000, %rax, %r9
	movl	263024+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	leaq	0(,%rax,4), %rdx
	addq	%rdx, %rax
	salq	$2, %rax
	addq	%rax, %r9
	movl	-4(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	leaq	(%r9,%rax), %rdx
	movl	-8(%rbp), %eax
	cltq
	addq	%rdx, %rax
	leaq	-1111(%rax), %r10
	movl	-16(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	leaq	0(,%rax,4), %rdx
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-12(%rbp), %eax
	cltq
	addq	%rdx, %rax
	leaq	-101(%rax), %r9
	leaq	10007(%r10), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	leaq	0(,%r9,8), %rdx
	leaq	coefy2.10(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	imulq	$1000, %rax, %r9
	movl	263024+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	leaq	0(,%rax,4), %rdx
	addq	%rdx, %rax
	salq	$2, %rax
	addq	%rax, %r9
	movl	-4(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	leaq	(%r9,%rax), %rdx
	movl	-8(%rbp), %eax
	cltq
	addq	%rdx, %rax
	leaq	-1111(%rax), %r10
	movl	-16(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	leaq	0(,%rax,4), %rdx
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-12(%rbp), %eax
	cltq
	addq	%rdx, %rax
	leaq	-101(%rax), %r9
	leaq	20007(%r10), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	leaq	0(,%r9,8), %rdx
	leaq	coefz2.9(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	-16(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	leaq	0(,%rax,4), %rdx
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-12(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$101, %rax
	leaq	0(,%rax,8), %rdx
	leaq	coefx2.11(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movl	-16(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	leaq	0(,%rax,4), %rdx
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-12(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$101, %rax
	leaq	0(,%rax,8), %rdx
	leaq	coefy2.10(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	addsd	%xmm0, %xmm1
	movl	-16(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	leaq	0(,%rax,4), %rdx
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-12(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$101, %rax
	leaq	0(,%rax,8), %rdx
	leaq	coefz2.9(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	-16(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	leaq	0(,%rax,4), %rdx
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-12(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$101, %rax
	addsd	%xmm1, %xmm0
	addq	$32892, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	addl	$1, -8(%rbp)
	jmp	.L22
.L30:
	nop
	addl	$1, -4(%rbp)
	jmp	.L23
.L29:
	nop
	movl	$0, -12(%rbp)
	movl	263024+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 263024+__BLNK__(%rip)
	jmp	.L24
.L28:
	nop
	movl	247260+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 247260+__BLNK__(%rip)
	jmp	.L25
.L27:
	nop
	nop
	popq	%rbp
	.cfi_def_cfa 7, 8
	ret
	.cfi_endproc
.LFE2:
	.size	cndns4_, .-cndns4_
	.section	.rodata
	.align 8
.LC7:
	.string	"/work/main/legacy_fortran/TOO.FOR"
.LC8:
	.ascii	"ITER = 0"
.LC11:
	.ascii	"WI (Y) "
.LC12:
	.ascii	"TRUNCATED AT NCOUNT="
	.text
	.globl	zwakein_
	.type	zwakein_, @function
zwakein_:
.LFB3:
	.cfi_startproc
	pushq	%rbp
	.cfi_def_cfa_offset 16
	.cfi_offset 6, -16
	movq	%rsp, %rbp
	.cfi_def_cfa_register 6
	pushq	%r13
	pushq	%r12
	pushq	%rbx
	subq	$3512, %rsp
	.cfi_offset 13, -24
	.cfi_offset 12, -32
	.cfi_offset 3, -40
	movsd	.LC1(%rip), %xmm0
	movsd	%xmm0, -56(%rbp)
	movl	262200+__BLNK__(%rip), %edx
	movl	__BLNK__(%rip), %eax
	imull	%edx, %eax
	movl	%eax, -60(%rbp)
	movsd	257368+__BLNK__(%rip), %xmm0
	movsd	.LC2(%rip), %xmm1
	divsd	%xmm1, %xmm0
	movapd	%xmm0, %xmm1
	movsd	.LC3(%rip), %xmm0
	mulsd	%xmm1, %xmm0
	movsd	%xmm0, -72(%rbp)
	movl	257360+__BLNK__(%rip), %eax
	testl	%eax, %eax
	jne	.L32
	movl	__BLNK__(%rip), %ecx
	movl	$1, 247260+__BLNK__(%rip)
.L36:
	movl	247260+__BLNK__(%rip), %eax
	cmpl	%eax, %ecx
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L69
	movl	262200+__BLNK__(%rip), %esi
	movl	$1, 263024+__BLNK__(%rip)
.L35:
	movl	263024+__BLNK__(%rip), %eax
	cmpl	%eax, %esi
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L70
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$30910, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movl	263024+__BLNK__(%rip), %eax
	pxor	%xmm0, %xmm0
	cvtsi2ssl	%eax, %xmm0
	pxor	%xmm2, %xmm2
	cvtss2sd	%xmm0, %xmm2
	movsd	247272+__BLNK__(%rip), %xmm0
	mulsd	%xmm2, %xmm0
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addsd	%xmm1, %xmm0
	addq	$30970, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	leaq	-21(%rax), %r8
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	leaq	-21(%rax), %rdi
	leaq	30970(%r8), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	leaq	0(,%rdi,8), %rdx
	leaq	xowl.8(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %r8
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	leaq	-21(%rax), %rdi
	leaq	30920(%r8), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	leaq	31170(%rdi), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	leaq	-21(%rax), %r8
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	leaq	-21(%rax), %rdi
	leaq	31170(%r8), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	leaq	0(,%rdi,8), %rdx
	leaq	yowl.7(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %r8
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	leaq	-21(%rax), %rdi
	leaq	30930(%r8), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	leaq	31370(%rdi), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	leaq	-21(%rax), %r8
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	leaq	-21(%rax), %rdi
	leaq	31370(%r8), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	leaq	0(,%rdi,8), %rdx
	leaq	zowl.6(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$30940, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movl	263024+__BLNK__(%rip), %eax
	pxor	%xmm0, %xmm0
	cvtsi2ssl	%eax, %xmm0
	pxor	%xmm2, %xmm2
	cvtss2sd	%xmm0, %xmm2
	movsd	247272+__BLNK__(%rip), %xmm0
	mulsd	%xmm2, %xmm0
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addsd	%xmm1, %xmm0
	addq	$31570, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	leaq	-21(%rax), %r8
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	leaq	-21(%rax), %rdi
	leaq	31570(%r8), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	leaq	0(,%rdi,8), %rdx
	leaq	xowr.5(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %r8
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	leaq	-21(%rax), %rdi
	leaq	30950(%r8), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	leaq	31770(%rdi), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	leaq	-21(%rax), %r8
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	leaq	-21(%rax), %rdi
	leaq	31770(%r8), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	leaq	0(,%rdi,8), %rdx
	leaq	yowr.4(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %r8
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	leaq	-21(%rax), %rdi
	leaq	30960(%r8), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	leaq	31970(%rdi), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	leaq	-21(%rax), %r8
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	leaq	-21(%rax), %rdi
	leaq	31970(%r8), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	leaq	0(,%rdi,8), %rdx
	leaq	zowr.3(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	263024+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 263024+__BLNK__(%rip)
	jmp	.L35
.L70:
	nop
	movl	247260+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 247260+__BLNK__(%rip)
	jmp	.L36
.L69:
	nop
.L32:
	movl	257376+__BLNK__(%rip), %eax
	cmpl	$2, %eax
	jne	.L71
	movl	__BLNK__(%rip), %r12d
	movl	$1, 247260+__BLNK__(%rip)
.L61:
	movl	247260+__BLNK__(%rip), %eax
	cmpl	%eax, %r12d
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L72
	movl	262200+__BLNK__(%rip), %r13d
	movl	$1, 263024+__BLNK__(%rip)
.L60:
	movl	263024+__BLNK__(%rip), %eax
	cmpl	%eax, %r13d
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L73
	movl	247260+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, -76(%rbp)
	movl	247260+__BLNK__(%rip), %eax
	subl	$1, %eax
	movl	%eax, -80(%rbp)
	movl	263024+__BLNK__(%rip), %eax
	subl	$1, %eax
	movl	%eax, -84(%rbp)
	movl	263024+__BLNK__(%rip), %eax
	movl	%eax, -40(%rbp)
	movl	247260+__BLNK__(%rip), %eax
	movl	%eax, -36(%rbp)
	movl	263024+__BLNK__(%rip), %eax
	cmpl	$1, %eax
	jne	.L40
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$30970, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$30910, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -928(%rbp,%rax,8)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31170, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$30920, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$2, %rax
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -928(%rbp,%rax,8)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31370, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$30930, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$1, %rax
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -928(%rbp,%rax,8)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31570, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$30940, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -1408(%rbp,%rax,8)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31770, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$30950, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$2, %rax
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -1408(%rbp,%rax,8)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31970, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$30960, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$1, %rax
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -1408(%rbp,%rax,8)
	jmp	.L41
.L40:
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$30970, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-84(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	leaq	0(,%rax,8), %rdx
	leaq	xowl.8(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -928(%rbp,%rax,8)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31170, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-84(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	leaq	0(,%rax,8), %rdx
	leaq	yowl.7(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$2, %rax
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -928(%rbp,%rax,8)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31370, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-84(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	leaq	0(,%rax,8), %rdx
	leaq	zowl.6(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$1, %rax
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -928(%rbp,%rax,8)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31570, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-84(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	leaq	0(,%rax,8), %rdx
	leaq	xowr.5(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -1408(%rbp,%rax,8)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31770, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-84(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	leaq	0(,%rax,8), %rdx
	leaq	yowr.4(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$2, %rax
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -1408(%rbp,%rax,8)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31970, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-84(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	leaq	0(,%rax,8), %rdx
	leaq	zowr.3(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$1, %rax
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -1408(%rbp,%rax,8)
.L41:
	movq	345544+__BLNK__(%rip), %rax
	movq	%rax, %xmm0
	call	cos@PLT
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$32173, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	addsd	%xmm1, %xmm0
	movsd	%xmm0, -1888(%rbp,%rax,8)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	leaq	-21(%rax), %rcx
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$2, %rax
	leaq	32373(%rcx), %rdx
	leaq	0(,%rdx,8), %rcx
	leaq	__BLNK__(%rip), %rdx
	movsd	(%rcx,%rdx), %xmm0
	movsd	%xmm0, -1888(%rbp,%rax,8)
	movq	345544+__BLNK__(%rip), %rax
	movq	%rax, %xmm0
	call	sin@PLT
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$32573, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$1, %rax
	addsd	%xmm1, %xmm0
	movsd	%xmm0, -1888(%rbp,%rax,8)
	movq	345544+__BLNK__(%rip), %rax
	movq	%rax, %xmm0
	call	cos@PLT
	movl	-76(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$32173, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	addsd	%xmm1, %xmm0
	movsd	%xmm0, -2368(%rbp,%rax,8)
	movl	-76(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	leaq	-21(%rax), %rcx
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$2, %rax
	leaq	32373(%rcx), %rdx
	leaq	0(,%rdx,8), %rcx
	leaq	__BLNK__(%rip), %rdx
	movsd	(%rcx,%rdx), %xmm0
	movsd	%xmm0, -2368(%rbp,%rax,8)
	movq	345544+__BLNK__(%rip), %rax
	movq	%rax, %xmm0
	call	sin@PLT
	movl	-76(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$32573, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$1, %rax
	addsd	%xmm1, %xmm0
	movsd	%xmm0, -2368(%rbp,%rax,8)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	movsd	-928(%rbp,%rax,8), %xmm0
	movapd	%xmm0, %xmm3
	mulsd	%xmm0, %xmm3
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$2, %rax
	movsd	-928(%rbp,%rax,8), %xmm0
	movapd	%xmm0, %xmm2
	mulsd	%xmm0, %xmm2
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$1, %rax
	movsd	-928(%rbp,%rax,8), %xmm0
	movapd	%xmm0, %xmm1
	mulsd	%xmm0, %xmm1
	addsd	%xmm2, %xmm3
	movapd	%xmm3, %xmm0
	addsd	%xmm1, %xmm0
	movq	%xmm0, %rdx
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rbx
	movsd	.LC4(%rip), %xmm0
	movapd	%xmm0, %xmm1
	movq	%rdx, %xmm0
	call	pow@PLT
	movq	%xmm0, %rax
	movq	%rax, -2528(%rbp,%rbx,8)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	movsd	-1408(%rbp,%rax,8), %xmm0
	movapd	%xmm0, %xmm3
	mulsd	%xmm0, %xmm3
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$2, %rax
	movsd	-1408(%rbp,%rax,8), %xmm0
	movapd	%xmm0, %xmm2
	mulsd	%xmm0, %xmm2
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$1, %rax
	movsd	-1408(%rbp,%rax,8), %xmm0
	movapd	%xmm0, %xmm1
	mulsd	%xmm0, %xmm1
	addsd	%xmm2, %xmm3
	movapd	%xmm3, %xmm0
	addsd	%xmm1, %xmm0
	movq	%xmm0, %rdx
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rbx
	movsd	.LC4(%rip), %xmm0
	movapd	%xmm0, %xmm1
	movq	%rdx, %xmm0
	call	pow@PLT
	movq	%xmm0, %rax
	movq	%rax, -2848(%rbp,%rbx,8)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	movsd	-1888(%rbp,%rax,8), %xmm0
	movapd	%xmm0, %xmm3
	mulsd	%xmm0, %xmm3
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$2, %rax
	movsd	-1888(%rbp,%rax,8), %xmm0
	movapd	%xmm0, %xmm2
	mulsd	%xmm0, %xmm2
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$1, %rax
	movsd	-1888(%rbp,%rax,8), %xmm0
	movapd	%xmm0, %xmm1
	mulsd	%xmm0, %xmm1
	addsd	%xmm2, %xmm3
	movapd	%xmm3, %xmm0
	addsd	%xmm1, %xmm0
	movq	%xmm0, %rdx
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rbx
	movsd	.LC4(%rip), %xmm0
	movapd	%xmm0, %xmm1
	movq	%rdx, %xmm0
	call	pow@PLT
	movq	%xmm0, %rax
	movq	%rax, -2688(%rbp,%rbx,8)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	movsd	-2368(%rbp,%rax,8), %xmm0
	movapd	%xmm0, %xmm3
	mulsd	%xmm0, %xmm3
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$2, %rax
	movsd	-2368(%rbp,%rax,8), %xmm0
	movapd	%xmm0, %xmm2
	mulsd	%xmm0, %xmm2
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$1, %rax
	movsd	-2368(%rbp,%rax,8), %xmm0
	movapd	%xmm0, %xmm1
	mulsd	%xmm0, %xmm1
	addsd	%xmm2, %xmm3
	movapd	%xmm3, %xmm0
	addsd	%xmm1, %xmm0
	movq	%xmm0, %rdx
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rbx
	movsd	.LC4(%rip), %xmm0
	movapd	%xmm0, %xmm1
	movq	%rdx, %xmm0
	call	pow@PLT
	movq	%xmm0, %rax
	movq	%rax, -3008(%rbp,%rbx,8)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	movsd	-1888(%rbp,%rax,8), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	movsd	-2688(%rbp,%rax,8), %xmm1
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	divsd	%xmm1, %xmm0
	movsd	%xmm0, -1888(%rbp,%rax,8)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$2, %rax
	movsd	-1888(%rbp,%rax,8), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	movsd	-2688(%rbp,%rax,8), %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$2, %rax
	divsd	%xmm1, %xmm0
	movsd	%xmm0, -1888(%rbp,%rax,8)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$1, %rax
	movsd	-1888(%rbp,%rax,8), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	movsd	-2688(%rbp,%rax,8), %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$1, %rax
	divsd	%xmm1, %xmm0
	movsd	%xmm0, -1888(%rbp,%rax,8)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	movsd	-2368(%rbp,%rax,8), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	movsd	-3008(%rbp,%rax,8), %xmm1
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	divsd	%xmm1, %xmm0
	movsd	%xmm0, -2368(%rbp,%rax,8)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$2, %rax
	movsd	-2368(%rbp,%rax,8), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	movsd	-3008(%rbp,%rax,8), %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$2, %rax
	divsd	%xmm1, %xmm0
	movsd	%xmm0, -2368(%rbp,%rax,8)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$1, %rax
	movsd	-2368(%rbp,%rax,8), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	movsd	-3008(%rbp,%rax,8), %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$1, %rax
	divsd	%xmm1, %xmm0
	movsd	%xmm0, -2368(%rbp,%rax,8)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	leaq	-21(%rax), %rsi
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	leaq	-21(%rax), %rcx
	leaq	0(,%rsi,8), %rdx
	leaq	xowl.8(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	leaq	30970(%rcx), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	leaq	0(,%rax,8), %rdx
	leaq	yowl.7(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$2, %rax
	movsd	-1888(%rbp,%rax,8), %xmm2
	movsd	247272+__BLNK__(%rip), %xmm0
	mulsd	%xmm2, %xmm0
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	movsd	-1888(%rbp,%rax,8), %xmm2
	divsd	%xmm2, %xmm0
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addsd	%xmm1, %xmm0
	addq	$31170, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	leaq	0(,%rax,8), %rdx
	leaq	zowl.6(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$1, %rax
	movsd	-1888(%rbp,%rax,8), %xmm2
	movsd	247272+__BLNK__(%rip), %xmm0
	mulsd	%xmm2, %xmm0
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	movsd	-1888(%rbp,%rax,8), %xmm2
	divsd	%xmm2, %xmm0
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addsd	%xmm1, %xmm0
	addq	$31370, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	leaq	-21(%rax), %rsi
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	leaq	-21(%rax), %rcx
	leaq	0(,%rsi,8), %rdx
	leaq	xowr.5(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	leaq	31570(%rcx), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	leaq	0(,%rax,8), %rdx
	leaq	yowr.4(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$2, %rax
	movsd	-2368(%rbp,%rax,8), %xmm2
	movsd	247272+__BLNK__(%rip), %xmm0
	mulsd	%xmm2, %xmm0
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	movsd	-2368(%rbp,%rax,8), %xmm2
	divsd	%xmm2, %xmm0
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addsd	%xmm1, %xmm0
	addq	$31770, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	leaq	0(,%rax,8), %rdx
	leaq	zowr.3(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$1, %rax
	movsd	-2368(%rbp,%rax,8), %xmm2
	movsd	247272+__BLNK__(%rip), %xmm0
	mulsd	%xmm2, %xmm0
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	movsd	-2368(%rbp,%rax,8), %xmm2
	divsd	%xmm2, %xmm0
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addsd	%xmm1, %xmm0
	addq	$31970, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	movsd	-928(%rbp,%rax,8), %xmm1
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	movsd	-1888(%rbp,%rax,8), %xmm0
	mulsd	%xmm0, %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$2, %rax
	movsd	-928(%rbp,%rax,8), %xmm2
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$2, %rax
	movsd	-1888(%rbp,%rax,8), %xmm0
	mulsd	%xmm2, %xmm0
	addsd	%xmm0, %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$1, %rax
	movsd	-928(%rbp,%rax,8), %xmm2
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$1, %rax
	movsd	-1888(%rbp,%rax,8), %xmm0
	mulsd	%xmm2, %xmm0
	addsd	%xmm1, %xmm0
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	movsd	-2528(%rbp,%rax,8), %xmm1
	divsd	%xmm1, %xmm0
	movsd	%xmm0, -96(%rbp)
	movsd	.LC1(%rip), %xmm0
	subsd	-96(%rbp), %xmm0
	movq	.LC5(%rip), %xmm1
	andpd	%xmm1, %xmm0
	movsd	%xmm0, -104(%rbp)
	movsd	.LC6(%rip), %xmm0
	comisd	-104(%rbp), %xmm0
	jbe	.L67
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	pxor	%xmm0, %xmm0
	movsd	%xmm0, -288(%rbp,%rax,8)
	jmp	.L44
.L67:
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rbx
	movq	-96(%rbp), %rax
	movq	%rax, %xmm0
	call	acos@PLT
	movq	%xmm0, %rax
	movq	%rax, -288(%rbp,%rbx,8)
.L44:
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	movsd	-1408(%rbp,%rax,8), %xmm1
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	movsd	-2368(%rbp,%rax,8), %xmm0
	mulsd	%xmm0, %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$2, %rax
	movsd	-1408(%rbp,%rax,8), %xmm2
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$2, %rax
	movsd	-2368(%rbp,%rax,8), %xmm0
	mulsd	%xmm2, %xmm0
	addsd	%xmm0, %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$1, %rax
	movsd	-1408(%rbp,%rax,8), %xmm2
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	addq	%rax, %rax
	addq	%rdx, %rax
	subq	$1, %rax
	movsd	-2368(%rbp,%rax,8), %xmm0
	mulsd	%xmm2, %xmm0
	addsd	%xmm1, %xmm0
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	movsd	-2848(%rbp,%rax,8), %xmm1
	divsd	%xmm1, %xmm0
	movsd	%xmm0, -112(%rbp)
	movsd	.LC1(%rip), %xmm0
	subsd	-112(%rbp), %xmm0
	movq	.LC5(%rip), %xmm1
	andpd	%xmm1, %xmm0
	movsd	%xmm0, -104(%rbp)
	movsd	.LC6(%rip), %xmm0
	comisd	-104(%rbp), %xmm0
	jbe	.L68
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	pxor	%xmm0, %xmm0
	movsd	%xmm0, -448(%rbp,%rax,8)
	jmp	.L47
.L68:
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rbx
	movq	-112(%rbp), %rax
	movq	%rax, %xmm0
	call	acos@PLT
	movq	%xmm0, %rax
	movq	%rax, -448(%rbp,%rbx,8)
.L47:
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rdx
	leaq	-448(%rbp), %rax
	salq	$3, %rdx
	addq	%rax, %rdx
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rcx
	leaq	-288(%rbp), %rax
	salq	$3, %rcx
	addq	%rcx, %rax
	movq	%rdx, %rcx
	movq	%rax, %rdx
	leaq	247260+__BLNK__(%rip), %rax
	movq	%rax, %rsi
	leaq	263024+__BLNK__(%rip), %rax
	movq	%rax, %rdi
	call	vlmang_@PLT
	movl	257360+__BLNK__(%rip), %edx
	movl	vlmfix_(%rip), %eax
	cmpl	%eax, %edx
	jge	.L48
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	movsd	-288(%rbp,%rax,8), %xmm0
	movq	.LC5(%rip), %xmm1
	andpd	%xmm0, %xmm1
	movsd	-72(%rbp), %xmm0
	comisd	%xmm1, %xmm0
	jbe	.L49
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	leaq	0(,%rax,4), %rdx
	leaq	nodel.2(%rip), %rax
	movl	$1, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	movsd	-448(%rbp,%rax,8), %xmm0
	movq	.LC5(%rip), %xmm1
	andpd	%xmm0, %xmm1
	movsd	-72(%rbp), %xmm0
	comisd	%xmm1, %xmm0
	jbe	.L49
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	leaq	0(,%rax,4), %rdx
	leaq	noder.1(%rip), %rax
	movl	$1, (%rdx,%rax)
	movl	263024+__BLNK__(%rip), %edx
	movl	262200+__BLNK__(%rip), %eax
	cmpl	%eax, %edx
	sete	%al
	movzbl	%al, %edx
	movl	247260+__BLNK__(%rip), %ecx
	movl	__BLNK__(%rip), %eax
	cmpl	%eax, %ecx
	sete	%al
	movzbl	%al, %eax
	andl	%edx, %eax
	testl	%eax, %eax
	je	.L49
	movl	$0, -44(%rbp)
	movl	$0, -48(%rbp)
	movl	__BLNK__(%rip), %ecx
	movl	$1, -36(%rbp)
.L55:
	cmpl	%ecx, -36(%rbp)
	setg	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L74
	movl	262200+__BLNK__(%rip), %esi
	movl	$1, -40(%rbp)
.L54:
	cmpl	%esi, -40(%rbp)
	setg	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L75
	movl	-36(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-40(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	leaq	0(,%rax,4), %rdx
	leaq	nodel.2(%rip), %rax
	movl	(%rdx,%rax), %eax
	addl	%eax, -44(%rbp)
	movl	-36(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-40(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	leaq	0(,%rax,4), %rdx
	leaq	noder.1(%rip), %rax
	movl	(%rdx,%rax), %eax
	addl	%eax, -48(%rbp)
	addl	$1, -40(%rbp)
	jmp	.L54
.L75:
	nop
	addl	$1, -36(%rbp)
	jmp	.L55
.L74:
	nop
	movl	-44(%rbp), %eax
	cmpl	-60(%rbp), %eax
	sete	%al
	movzbl	%al, %edx
	movl	-48(%rbp), %eax
	cmpl	-60(%rbp), %eax
	sete	%al
	movzbl	%al, %eax
	andl	%edx, %eax
	testl	%eax, %eax
	je	.L49
	leaq	.LC7(%rip), %rax
	movq	%rax, -3528(%rbp)
	movl	$806, -3520(%rbp)
	movl	$128, -3536(%rbp)
	movl	$9, -3532(%rbp)
	leaq	-3536(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write@PLT
	leaq	-3536(%rbp), %rax
	movl	$8, %edx
	leaq	.LC8(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_character_write@PLT
	leaq	-3536(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write_done@PLT
	movl	$0, 257380+__BLNK__(%rip)
	pxor	%xmm0, %xmm0
	movsd	%xmm0, 353448+__BLNK__(%rip)
	movl	__BLNK__(%rip), %ebx
	movl	$1, -36(%rbp)
.L57:
	cmpl	%ebx, -36(%rbp)
	setg	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L76
	movl	-36(%rbp), %eax
	addl	$1, %eax
	movl	%eax, -116(%rbp)
	movl	-36(%rbp), %eax
	cltq
	leaq	-1(%rax), %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	addq	$32573, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movl	-116(%rbp), %eax
	cltq
	leaq	-1(%rax), %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	addq	$32573, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	addsd	%xmm1, %xmm0
	movsd	.LC9(%rip), %xmm1
	divsd	%xmm1, %xmm0
	movl	-36(%rbp), %eax
	cltq
	subq	$1, %rax
	movq	.LC10(%rip), %xmm1
	xorpd	%xmm1, %xmm0
	addq	$44004, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	leaq	.LC7(%rip), %rax
	movq	%rax, -3528(%rbp)
	movl	$812, -3520(%rbp)
	movl	$128, -3536(%rbp)
	movl	$9, -3532(%rbp)
	leaq	-3536(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write@PLT
	leaq	-3536(%rbp), %rax
	movl	$7, %edx
	leaq	.LC11(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_character_write@PLT
	movl	-36(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$44004, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	leaq	(%rdx,%rax), %rcx
	leaq	-3536(%rbp), %rax
	movl	$8, %edx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_real_write@PLT
	leaq	-3536(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write_done@PLT
	addl	$1, -36(%rbp)
	jmp	.L57
.L76:
	nop
	call	vortex_
	call	ppitch_
	call	vpitch_
	jmp	.L49
.L48:
	movl	263024+__BLNK__(%rip), %edx
	movl	262200+__BLNK__(%rip), %eax
	cmpl	%eax, %edx
	sete	%al
	movzbl	%al, %edx
	movl	247260+__BLNK__(%rip), %ecx
	movl	__BLNK__(%rip), %eax
	cmpl	%eax, %ecx
	sete	%al
	movzbl	%al, %eax
	andl	%edx, %eax
	testl	%eax, %eax
	je	.L49
	leaq	.LC7(%rip), %rax
	movq	%rax, -3528(%rbp)
	movl	$823, -3520(%rbp)
	movl	$128, -3536(%rbp)
	movl	$9, -3532(%rbp)
	leaq	-3536(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write@PLT
	leaq	-3536(%rbp), %rax
	movl	$8, %edx
	leaq	.LC8(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_character_write@PLT
	leaq	-3536(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write_done@PLT
	leaq	.LC7(%rip), %rax
	movq	%rax, -3528(%rbp)
	movl	$824, -3520(%rbp)
	movl	$128, -3536(%rbp)
	movl	$9, -3532(%rbp)
	leaq	-3536(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write@PLT
	leaq	-3536(%rbp), %rax
	movl	$20, %edx
	leaq	.LC12(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_character_write@PLT
	leaq	-3536(%rbp), %rax
	movl	$4, %edx
	leaq	257360+__BLNK__(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_integer_write@PLT
	leaq	-3536(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write_done@PLT
	movl	$0, 257380+__BLNK__(%rip)
	pxor	%xmm0, %xmm0
	movsd	%xmm0, 353448+__BLNK__(%rip)
	movl	__BLNK__(%rip), %ebx
	movl	$1, -36(%rbp)
.L59:
	cmpl	%ebx, -36(%rbp)
	setg	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L77
	movl	-36(%rbp), %eax
	addl	$1, %eax
	movl	%eax, -116(%rbp)
	movl	-36(%rbp), %eax
	cltq
	leaq	-1(%rax), %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	addq	$32573, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movl	-116(%rbp), %eax
	cltq
	leaq	-1(%rax), %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	addq	$32573, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	addsd	%xmm1, %xmm0
	movsd	.LC9(%rip), %xmm1
	divsd	%xmm1, %xmm0
	movl	-36(%rbp), %eax
	cltq
	subq	$1, %rax
	movq	.LC10(%rip), %xmm1
	xorpd	%xmm1, %xmm0
	addq	$44004, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	leaq	.LC7(%rip), %rax
	movq	%rax, -3528(%rbp)
	movl	$830, -3520(%rbp)
	movl	$128, -3536(%rbp)
	movl	$9, -3532(%rbp)
	leaq	-3536(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write@PLT
	leaq	-3536(%rbp), %rax
	movl	$7, %edx
	leaq	.LC11(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_character_write@PLT
	movl	-36(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$44004, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	leaq	(%rdx,%rax), %rcx
	leaq	-3536(%rbp), %rax
	movl	$8, %edx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_real_write@PLT
	leaq	-3536(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write_done@PLT
	addl	$1, -36(%rbp)
	jmp	.L59
.L77:
	nop
	call	vortex_
	call	ppitch_
	call	vpitch_
.L49:
	movl	263024+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 263024+__BLNK__(%rip)
	jmp	.L60
.L73:
	nop
	movl	247260+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 247260+__BLNK__(%rip)
	jmp	.L61
.L72:
	nop
	nop
.L71:
	nop
	addq	$3512, %rsp
	popq	%rbx
	popq	%r12
	popq	%r13
	popq	%rbp
	.cfi_def_cfa 7, 8
	ret
	.cfi_endproc
.LFE3:
	.size	zwakein_, .-zwakein_
	.globl	biotvec_
	.type	biotvec_, @function
biotvec_:
.LFB4:
	.cfi_startproc
	pushq	%rbp
	.cfi_def_cfa_offset 16
	.cfi_offset 6, -16
	movq	%rsp, %rbp
	.cfi_def_cfa_register 6
	pushq	%r13
	pushq	%r12
	pushq	%rbx
	subq	$24, %rsp
	.cfi_offset 13, -24
	.cfi_offset 12, -32
	.cfi_offset 3, -40
	movl	$1, 247264+__BLNK__(%rip)
	movl	__BLNK__(%rip), %ebx
	movl	$1, 247260+__BLNK__(%rip)
.L82:
	movl	247260+__BLNK__(%rip), %eax
	cmpl	%eax, %ebx
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L104
	movl	4+__BLNK__(%rip), %r12d
	movl	$1, 247256+__BLNK__(%rip)
.L81:
	movl	247256+__BLNK__(%rip), %eax
	cmpl	%eax, %r12d
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L105
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	247256+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43308, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 8+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	247256+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43508, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 16+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	247256+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43708, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 24+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	247256+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43208, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 32+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	247256+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43408, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 40+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	247256+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43608, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 48+__BLNK__(%rip)
	call	bigsub_
	movl	247256+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 247256+__BLNK__(%rip)
	jmp	.L81
.L105:
	nop
	movl	247260+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 247260+__BLNK__(%rip)
	jmp	.L82
.L104:
	nop
	movl	$2, 247264+__BLNK__(%rip)
	movl	__BLNK__(%rip), %ebx
	movl	$1, 247260+__BLNK__(%rip)
.L92:
	movl	247260+__BLNK__(%rip), %eax
	cmpl	%eax, %ebx
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L106
	movl	4+__BLNK__(%rip), %r12d
	movl	$1, 247256+__BLNK__(%rip)
.L91:
	movl	247256+__BLNK__(%rip), %eax
	cmpl	%eax, %r12d
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L107
	movl	247256+__BLNK__(%rip), %eax
	movl	262216+__BLNK__(%rip), %r13d
	movl	%eax, 263024+__BLNK__(%rip)
.L90:
	movl	263024+__BLNK__(%rip), %eax
	cmpl	%eax, %r13d
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L108
	movl	263024+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, -36(%rbp)
	movl	263024+__BLNK__(%rip), %edx
	movl	4+__BLNK__(%rip), %eax
	cmpl	%eax, %edx
	jge	.L86
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43208, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 8+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43408, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 16+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43608, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 24+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-36(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43208, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 32+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-36(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43408, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 40+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-36(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43608, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 48+__BLNK__(%rip)
	call	bigsub_
.L86:
	movl	263024+__BLNK__(%rip), %edx
	movl	4+__BLNK__(%rip), %eax
	cmpl	%eax, %edx
	jne	.L87
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43208, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 8+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43408, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 16+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43608, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 24+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$30910, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 32+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$30920, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 40+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$30930, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 48+__BLNK__(%rip)
	call	bigsub_
.L87:
	movl	263024+__BLNK__(%rip), %edx
	movl	262184+__BLNK__(%rip), %eax
	cmpl	%eax, %edx
	jne	.L88
	movl	263024+__BLNK__(%rip), %edx
	movl	4+__BLNK__(%rip), %eax
	subl	%eax, %edx
	movl	%edx, -40(%rbp)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$30910, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 8+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$30920, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 16+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$30930, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 24+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-40(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$30970, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 32+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-40(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31170, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 40+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-40(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31370, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 48+__BLNK__(%rip)
	call	bigsub_
.L88:
	movl	263024+__BLNK__(%rip), %edx
	movl	262184+__BLNK__(%rip), %eax
	cmpl	%eax, %edx
	jle	.L89
	movl	263024+__BLNK__(%rip), %edx
	movl	4+__BLNK__(%rip), %eax
	subl	%eax, %edx
	movl	%edx, -40(%rbp)
	movl	263024+__BLNK__(%rip), %edx
	movl	262184+__BLNK__(%rip), %eax
	subl	%eax, %edx
	movl	%edx, -44(%rbp)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-44(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$30970, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 8+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-44(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31170, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 16+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-44(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31370, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 24+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-40(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$30970, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 32+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-40(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31170, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 40+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-40(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31370, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 48+__BLNK__(%rip)
	call	bigsub_
.L89:
	movl	263024+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 263024+__BLNK__(%rip)
	jmp	.L90
.L108:
	nop
	movl	247256+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 247256+__BLNK__(%rip)
	jmp	.L91
.L107:
	nop
	movl	247260+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 247260+__BLNK__(%rip)
	jmp	.L92
.L106:
	nop
	movl	__BLNK__(%rip), %ebx
	movl	$1, 247260+__BLNK__(%rip)
.L102:
	movl	247260+__BLNK__(%rip), %eax
	cmpl	%eax, %ebx
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L109
	movl	4+__BLNK__(%rip), %r12d
	movl	$1, 247256+__BLNK__(%rip)
.L101:
	movl	247256+__BLNK__(%rip), %eax
	cmpl	%eax, %r12d
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L110
	movl	247256+__BLNK__(%rip), %eax
	movl	262216+__BLNK__(%rip), %r13d
	movl	%eax, 263024+__BLNK__(%rip)
.L100:
	movl	263024+__BLNK__(%rip), %eax
	cmpl	%eax, %r13d
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L111
	movl	263024+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, -36(%rbp)
	movl	263024+__BLNK__(%rip), %edx
	movl	4+__BLNK__(%rip), %eax
	cmpl	%eax, %edx
	jge	.L96
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43308, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 32+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43508, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 40+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43708, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 48+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-36(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43308, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 8+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-36(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43508, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 16+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-36(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43708, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 24+__BLNK__(%rip)
	call	bigsub_
.L96:
	movl	263024+__BLNK__(%rip), %edx
	movl	4+__BLNK__(%rip), %eax
	cmpl	%eax, %edx
	jne	.L97
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43308, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 32+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43508, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 40+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43708, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 48+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$30940, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 8+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$30950, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 16+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$30960, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 24+__BLNK__(%rip)
	call	bigsub_
.L97:
	movl	263024+__BLNK__(%rip), %edx
	movl	262184+__BLNK__(%rip), %eax
	cmpl	%eax, %edx
	jne	.L98
	movl	263024+__BLNK__(%rip), %edx
	movl	4+__BLNK__(%rip), %eax
	subl	%eax, %edx
	movl	%edx, -40(%rbp)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$30940, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 32+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$30950, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 40+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$30960, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 48+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-40(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31570, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 8+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-40(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31770, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 16+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-40(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31970, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 24+__BLNK__(%rip)
	call	bigsub_
.L98:
	movl	263024+__BLNK__(%rip), %edx
	movl	262184+__BLNK__(%rip), %eax
	cmpl	%eax, %edx
	jle	.L99
	movl	263024+__BLNK__(%rip), %edx
	movl	4+__BLNK__(%rip), %eax
	subl	%eax, %edx
	movl	%edx, -40(%rbp)
	movl	263024+__BLNK__(%rip), %edx
	movl	262184+__BLNK__(%rip), %eax
	subl	%eax, %edx
	movl	%edx, -44(%rbp)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-44(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31570, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 32+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-44(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31770, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 40+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-44(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31970, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 48+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-40(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31570, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 8+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-40(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31770, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 16+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-40(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31970, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 24+__BLNK__(%rip)
	call	bigsub_
.L99:
	movl	263024+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 263024+__BLNK__(%rip)
	jmp	.L100
.L111:
	nop
	movl	247256+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 247256+__BLNK__(%rip)
	jmp	.L101
.L110:
	nop
	movl	247260+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 247260+__BLNK__(%rip)
	jmp	.L102
.L109:
	nop
	nop
	addq	$24, %rsp
	popq	%rbx
	popq	%r12
	popq	%r13
	popq	%rbp
	.cfi_def_cfa 7, 8
	ret
	.cfi_endproc
.LFE4:
	.size	biotvec_, .-biotvec_
	.globl	bigsub_
	.type	bigsub_, @function
bigsub_:
.LFB5:
	.cfi_startproc
	pushq	%rbp
	.cfi_def_cfa_offset 16
	.cfi_offset 6, -16
	movq	%rsp, %rbp
	.cfi_def_cfa_register 6
	pushq	%r13
	pushq	%r12
	pushq	%rbx
	subq	$296, %rsp
	.cfi_offset 13, -24
	.cfi_offset 12, -32
	.cfi_offset 3, -40
	movsd	8+__BLNK__(%rip), %xmm0
	movsd	%xmm0, -56(%rbp)
	movsd	16+__BLNK__(%rip), %xmm0
	movsd	%xmm0, -64(%rbp)
	movsd	24+__BLNK__(%rip), %xmm0
	movsd	%xmm0, -72(%rbp)
	movsd	32+__BLNK__(%rip), %xmm0
	movsd	%xmm0, -80(%rbp)
	movsd	40+__BLNK__(%rip), %xmm0
	movsd	%xmm0, -88(%rbp)
	movsd	48+__BLNK__(%rip), %xmm0
	movsd	%xmm0, -96(%rbp)
	movl	345556+__BLNK__(%rip), %r13d
	movl	$1, 345552+__BLNK__(%rip)
.L150:
	movl	345552+__BLNK__(%rip), %eax
	cmpl	%eax, %r13d
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L161
	movl	345552+__BLNK__(%rip), %eax
	cmpl	$2, %eax
	jne	.L114
	movsd	-56(%rbp), %xmm0
	movsd	%xmm0, 32+__BLNK__(%rip)
	movsd	-64(%rbp), %xmm0
	movq	.LC10(%rip), %xmm1
	xorpd	%xmm1, %xmm0
	movsd	%xmm0, 40+__BLNK__(%rip)
	movsd	-72(%rbp), %xmm0
	movsd	%xmm0, 48+__BLNK__(%rip)
	movsd	-80(%rbp), %xmm0
	movsd	%xmm0, 8+__BLNK__(%rip)
	movsd	-88(%rbp), %xmm0
	movq	.LC10(%rip), %xmm1
	xorpd	%xmm1, %xmm0
	movsd	%xmm0, 16+__BLNK__(%rip)
	movsd	-96(%rbp), %xmm0
	movsd	%xmm0, 24+__BLNK__(%rip)
.L114:
	movl	345552+__BLNK__(%rip), %eax
	cmpl	$3, %eax
	jne	.L115
	movsd	-64(%rbp), %xmm0
	movsd	%xmm0, 40+__BLNK__(%rip)
	movsd	-88(%rbp), %xmm0
	movsd	%xmm0, 16+__BLNK__(%rip)
	movsd	.LC1(%rip), %xmm0
	subsd	-56(%rbp), %xmm0
	movapd	%xmm0, %xmm1
	movsd	353760+__BLNK__(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, -104(%rbp)
	movsd	353768+__BLNK__(%rip), %xmm7
	movsd	%xmm7, -312(%rbp)
	movsd	345544+__BLNK__(%rip), %xmm0
	movapd	%xmm0, %xmm3
	addsd	%xmm0, %xmm3
	movq	%xmm3, %rax
	movq	%rax, %xmm0
	call	cos@PLT
	movq	%xmm0, %rax
	movq	%rax, %xmm1
	mulsd	-104(%rbp), %xmm1
	movsd	-312(%rbp), %xmm0
	subsd	%xmm1, %xmm0
	movsd	%xmm0, 32+__BLNK__(%rip)
	movsd	-72(%rbp), %xmm0
	movq	.LC10(%rip), %xmm1
	xorpd	%xmm1, %xmm0
	movsd	%xmm0, -312(%rbp)
	movsd	345544+__BLNK__(%rip), %xmm0
	movapd	%xmm0, %xmm7
	addsd	%xmm0, %xmm7
	movq	%xmm7, %rax
	movq	%rax, %xmm0
	call	sin@PLT
	movq	%xmm0, %rax
	movq	%rax, %xmm3
	mulsd	-104(%rbp), %xmm3
	movsd	%xmm3, -320(%rbp)
	movsd	345544+__BLNK__(%rip), %xmm0
	movapd	%xmm0, %xmm4
	addsd	%xmm0, %xmm4
	movq	%xmm4, %rax
	movq	%rax, %xmm0
	call	cos@PLT
	movsd	-320(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movsd	-312(%rbp), %xmm0
	subsd	%xmm1, %xmm0
	movsd	%xmm0, 48+__BLNK__(%rip)
	movsd	.LC1(%rip), %xmm0
	subsd	-80(%rbp), %xmm0
	movapd	%xmm0, %xmm1
	movsd	353760+__BLNK__(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, -104(%rbp)
	movsd	353768+__BLNK__(%rip), %xmm5
	movsd	%xmm5, -312(%rbp)
	movsd	345544+__BLNK__(%rip), %xmm0
	movapd	%xmm0, %xmm6
	addsd	%xmm0, %xmm6
	movq	%xmm6, %rax
	movq	%rax, %xmm0
	call	cos@PLT
	movq	%xmm0, %rax
	movq	%rax, %xmm1
	mulsd	-104(%rbp), %xmm1
	movsd	-312(%rbp), %xmm0
	subsd	%xmm1, %xmm0
	movsd	%xmm0, 8+__BLNK__(%rip)
	movsd	-96(%rbp), %xmm0
	movq	.LC10(%rip), %xmm1
	xorpd	%xmm1, %xmm0
	movsd	%xmm0, -312(%rbp)
	movsd	345544+__BLNK__(%rip), %xmm0
	movapd	%xmm0, %xmm5
	addsd	%xmm0, %xmm5
	movq	%xmm5, %rax
	movq	%rax, %xmm0
	call	sin@PLT
	movq	%xmm0, %rax
	movq	%rax, %xmm4
	mulsd	-104(%rbp), %xmm4
	movsd	%xmm4, -320(%rbp)
	movsd	345544+__BLNK__(%rip), %xmm0
	movapd	%xmm0, %xmm7
	addsd	%xmm0, %xmm7
	movq	%xmm7, %rax
	movq	%rax, %xmm0
	call	cos@PLT
	movsd	-320(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movsd	-312(%rbp), %xmm0
	subsd	%xmm1, %xmm0
	movsd	%xmm0, 24+__BLNK__(%rip)
.L115:
	movl	345552+__BLNK__(%rip), %eax
	cmpl	$4, %eax
	jne	.L116
	movsd	-64(%rbp), %xmm0
	movq	.LC10(%rip), %xmm1
	xorpd	%xmm1, %xmm0
	movsd	%xmm0, 16+__BLNK__(%rip)
	movsd	-88(%rbp), %xmm0
	movq	.LC10(%rip), %xmm1
	xorpd	%xmm1, %xmm0
	movsd	%xmm0, 40+__BLNK__(%rip)
	movsd	.LC1(%rip), %xmm0
	subsd	-56(%rbp), %xmm0
	movapd	%xmm0, %xmm1
	movsd	353760+__BLNK__(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, -104(%rbp)
	movsd	353768+__BLNK__(%rip), %xmm3
	movsd	%xmm3, -312(%rbp)
	movsd	345544+__BLNK__(%rip), %xmm0
	movapd	%xmm0, %xmm4
	addsd	%xmm0, %xmm4
	movq	%xmm4, %rax
	movq	%rax, %xmm0
	call	cos@PLT
	movq	%xmm0, %rax
	movq	%rax, %xmm1
	mulsd	-104(%rbp), %xmm1
	movsd	-312(%rbp), %xmm0
	subsd	%xmm1, %xmm0
	movsd	%xmm0, 8+__BLNK__(%rip)
	movsd	-72(%rbp), %xmm0
	movq	.LC10(%rip), %xmm1
	xorpd	%xmm1, %xmm0
	movsd	%xmm0, -312(%rbp)
	movsd	345544+__BLNK__(%rip), %xmm0
	movapd	%xmm0, %xmm6
	addsd	%xmm0, %xmm6
	movq	%xmm6, %rax
	movq	%rax, %xmm0
	call	sin@PLT
	movq	%xmm0, %rax
	movq	%rax, %xmm5
	mulsd	-104(%rbp), %xmm5
	movsd	%xmm5, -320(%rbp)
	movsd	345544+__BLNK__(%rip), %xmm0
	movapd	%xmm0, %xmm3
	addsd	%xmm0, %xmm3
	movq	%xmm3, %rax
	movq	%rax, %xmm0
	call	cos@PLT
	movsd	-320(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movsd	-312(%rbp), %xmm0
	subsd	%xmm1, %xmm0
	movsd	%xmm0, 24+__BLNK__(%rip)
	movsd	.LC1(%rip), %xmm0
	subsd	-80(%rbp), %xmm0
	movapd	%xmm0, %xmm1
	movsd	353760+__BLNK__(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, -104(%rbp)
	movsd	353768+__BLNK__(%rip), %xmm5
	movsd	%xmm5, -312(%rbp)
	movsd	345544+__BLNK__(%rip), %xmm0
	movapd	%xmm0, %xmm7
	addsd	%xmm0, %xmm7
	movq	%xmm7, %rax
	movq	%rax, %xmm0
	call	cos@PLT
	movq	%xmm0, %rax
	movq	%rax, %xmm1
	mulsd	-104(%rbp), %xmm1
	movsd	-312(%rbp), %xmm0
	subsd	%xmm1, %xmm0
	movsd	%xmm0, 32+__BLNK__(%rip)
	movsd	-96(%rbp), %xmm0
	movq	.LC10(%rip), %xmm1
	xorpd	%xmm1, %xmm0
	movsd	%xmm0, -312(%rbp)
	movsd	345544+__BLNK__(%rip), %xmm0
	movapd	%xmm0, %xmm4
	addsd	%xmm0, %xmm4
	movq	%xmm4, %rax
	movq	%rax, %xmm0
	call	sin@PLT
	movq	%xmm0, %rax
	movq	%rax, %xmm6
	mulsd	-104(%rbp), %xmm6
	movsd	%xmm6, -320(%rbp)
	movsd	345544+__BLNK__(%rip), %xmm0
	movapd	%xmm0, %xmm5
	addsd	%xmm0, %xmm5
	movq	%xmm5, %rax
	movq	%rax, %xmm0
	call	cos@PLT
	movsd	-320(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movsd	-312(%rbp), %xmm0
	subsd	%xmm1, %xmm0
	movsd	%xmm0, 48+__BLNK__(%rip)
.L116:
	movsd	8+__BLNK__(%rip), %xmm0
	movsd	32+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -192(%rbp)
	movsd	16+__BLNK__(%rip), %xmm0
	movsd	40+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -184(%rbp)
	movsd	24+__BLNK__(%rip), %xmm0
	movsd	48+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -176(%rbp)
	movl	257376+__BLNK__(%rip), %eax
	cmpl	$1, %eax
	jne	.L117
	movl	__BLNK__(%rip), %ebx
	movl	$1, -44(%rbp)
.L127:
	cmpl	%ebx, -44(%rbp)
	setg	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L162
	movl	4+__BLNK__(%rip), %r12d
	movl	$1, -48(%rbp)
.L126:
	cmpl	%r12d, -48(%rbp)
	setg	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L163
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$30007, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	32+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -224(%rbp)
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$30107, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	40+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -216(%rbp)
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$30207, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	48+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -208(%rbp)
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$30007, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	8+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -256(%rbp)
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$30107, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	16+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -248(%rbp)
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$30207, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	24+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -240(%rbp)
	movl	247264+__BLNK__(%rip), %eax
	cmpl	$1, %eax
	jne	.L120
	movl	345552+__BLNK__(%rip), %eax
	cmpl	$1, %eax
	jne	.L120
	movl	247260+__BLNK__(%rip), %eax
	cltq
	imulq	$1000, %rax, %rcx
	movl	247256+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	leaq	0(,%rax,4), %rdx
	addq	%rdx, %rax
	salq	$2, %rax
	addq	%rax, %rcx
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	leaq	(%rcx,%rax), %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$1111, %rax
	addq	$7, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	pxor	%xmm0, %xmm0
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	imulq	$1000, %rax, %rcx
	movl	247256+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	leaq	0(,%rax,4), %rdx
	addq	%rdx, %rax
	salq	$2, %rax
	addq	%rax, %rcx
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	leaq	(%rcx,%rax), %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$1111, %rax
	addq	$10007, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	pxor	%xmm0, %xmm0
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	imulq	$1000, %rax, %rcx
	movl	247256+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	leaq	0(,%rax,4), %rdx
	addq	%rdx, %rax
	salq	$2, %rax
	addq	%rax, %rcx
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	leaq	(%rcx,%rax), %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$1111, %rax
	addq	$20007, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	pxor	%xmm0, %xmm0
	movsd	%xmm0, (%rdx,%rax)
.L120:
	leaq	-304(%rbp), %rdx
	leaq	-256(%rbp), %rcx
	leaq	-224(%rbp), %rax
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	cross_
	leaq	-272(%rbp), %r8
	leaq	-264(%rbp), %rdi
	leaq	-232(%rbp), %rcx
	leaq	-304(%rbp), %rdx
	leaq	-256(%rbp), %rsi
	leaq	-224(%rbp), %rax
	movq	%r8, %r9
	movq	%rdi, %r8
	movq	%rax, %rdi
	call	smag_
	leaq	-128(%rbp), %rdi
	leaq	-120(%rbp), %rcx
	leaq	-256(%rbp), %rdx
	leaq	-224(%rbp), %rsi
	leaq	-192(%rbp), %rax
	movq	%rdi, %r8
	movq	%rax, %rdi
	call	dot_
	leaq	-160(%rbp), %rdx
	leaq	-272(%rbp), %rcx
	leaq	-304(%rbp), %rax
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	factor_
	movsd	-232(%rbp), %xmm0
	movq	.LC5(%rip), %xmm1
	andpd	%xmm1, %xmm0
	comisd	.LC6(%rip), %xmm0
	jbe	.L158
	movsd	-120(%rbp), %xmm0
	movsd	-232(%rbp), %xmm1
	divsd	%xmm1, %xmm0
	movsd	%xmm0, -40(%rbp)
	jmp	.L123
.L158:
	pxor	%xmm0, %xmm0
	movsd	%xmm0, -40(%rbp)
.L123:
	movsd	-264(%rbp), %xmm0
	movq	.LC5(%rip), %xmm1
	andpd	%xmm1, %xmm0
	comisd	.LC6(%rip), %xmm0
	jbe	.L124
	movsd	-128(%rbp), %xmm0
	movsd	-264(%rbp), %xmm2
	movapd	%xmm0, %xmm1
	divsd	%xmm2, %xmm1
	movsd	-40(%rbp), %xmm0
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -40(%rbp)
.L124:
	movsd	-40(%rbp), %xmm1
	movsd	.LC13(%rip), %xmm0
	mulsd	%xmm0, %xmm1
	movsd	-160(%rbp), %xmm0
	mulsd	%xmm0, %xmm1
	movsd	%xmm1, -312(%rbp)
	movq	262192+__BLNK__(%rip), %rax
	movq	%rax, %xmm0
	call	cos@PLT
	mulsd	-312(%rbp), %xmm0
	movsd	%xmm0, -312(%rbp)
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43092, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	sin@PLT
	mulsd	-312(%rbp), %xmm0
	movsd	257368+__BLNK__(%rip), %xmm2
	movapd	%xmm0, %xmm1
	divsd	%xmm2, %xmm1
	movl	247260+__BLNK__(%rip), %eax
	cltq
	imulq	$1000, %rax, %rcx
	movl	247256+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	leaq	0(,%rax,4), %rdx
	addq	%rdx, %rax
	salq	$2, %rax
	addq	%rax, %rcx
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	leaq	(%rcx,%rax), %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$1111, %rax
	addq	$7, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	cltq
	imulq	$1000, %rax, %rcx
	movl	247256+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	leaq	0(,%rax,4), %rdx
	addq	%rdx, %rax
	salq	$2, %rax
	addq	%rax, %rcx
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	leaq	(%rcx,%rax), %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$1111, %rax
	addsd	%xmm1, %xmm0
	addq	$7, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movsd	-40(%rbp), %xmm1
	movsd	.LC13(%rip), %xmm0
	mulsd	%xmm0, %xmm1
	movsd	-152(%rbp), %xmm0
	mulsd	%xmm0, %xmm1
	movsd	%xmm1, -312(%rbp)
	movq	262192+__BLNK__(%rip), %rax
	movq	%rax, %xmm0
	call	sin@PLT
	mulsd	-312(%rbp), %xmm0
	movsd	%xmm0, -312(%rbp)
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43092, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	cos@PLT
	mulsd	-312(%rbp), %xmm0
	movsd	257368+__BLNK__(%rip), %xmm2
	movapd	%xmm0, %xmm1
	divsd	%xmm2, %xmm1
	movl	247260+__BLNK__(%rip), %eax
	cltq
	imulq	$1000, %rax, %rcx
	movl	247256+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	leaq	0(,%rax,4), %rdx
	addq	%rdx, %rax
	salq	$2, %rax
	addq	%rax, %rcx
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	leaq	(%rcx,%rax), %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$1111, %rax
	addq	$10007, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	cltq
	imulq	$1000, %rax, %rcx
	movl	247256+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	leaq	0(,%rax,4), %rdx
	addq	%rdx, %rax
	salq	$2, %rax
	addq	%rax, %rcx
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	leaq	(%rcx,%rax), %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$1111, %rax
	addsd	%xmm1, %xmm0
	addq	$10007, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	imulq	$1000, %rax, %rcx
	movl	247256+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	leaq	0(,%rax,4), %rdx
	addq	%rdx, %rax
	salq	$2, %rax
	addq	%rax, %rcx
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	leaq	(%rcx,%rax), %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$1111, %rax
	addq	$20007, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm6
	movsd	%xmm6, -312(%rbp)
	movsd	-40(%rbp), %xmm1
	movsd	.LC13(%rip), %xmm0
	mulsd	%xmm0, %xmm1
	movsd	-144(%rbp), %xmm0
	mulsd	%xmm0, %xmm1
	movsd	%xmm1, -320(%rbp)
	movq	262192+__BLNK__(%rip), %rax
	movq	%rax, %xmm0
	call	cos@PLT
	movapd	%xmm0, %xmm7
	mulsd	-320(%rbp), %xmm7
	movsd	%xmm7, -320(%rbp)
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43092, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	cos@PLT
	mulsd	-320(%rbp), %xmm0
	movsd	257368+__BLNK__(%rip), %xmm2
	movapd	%xmm0, %xmm1
	divsd	%xmm2, %xmm1
	movl	247260+__BLNK__(%rip), %eax
	cltq
	imulq	$1000, %rax, %rcx
	movl	247256+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	leaq	0(,%rax,4), %rdx
	addq	%rdx, %rax
	salq	$2, %rax
	addq	%rax, %rcx
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	leaq	(%rcx,%rax), %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$1111, %rax
	movsd	-312(%rbp), %xmm0
	subsd	%xmm1, %xmm0
	addq	$20007, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	addl	$1, -48(%rbp)
	jmp	.L126
.L163:
	nop
	addl	$1, -44(%rbp)
	jmp	.L127
.L117:
	movl	257364+__BLNK__(%rip), %ebx
	movl	$1, -44(%rbp)
.L149:
	cmpl	%ebx, -44(%rbp)
	setg	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L164
	movl	262200+__BLNK__(%rip), %r12d
	movl	$1, -48(%rbp)
.L148:
	cmpl	%r12d, -48(%rbp)
	setg	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L165
	movl	-44(%rbp), %eax
	subl	$1, %eax
	movl	%eax, -108(%rbp)
	movl	-48(%rbp), %eax
	subl	$1, %eax
	movl	%eax, -112(%rbp)
	movl	257364+__BLNK__(%rip), %eax
	cmpl	%eax, -44(%rbp)
	jge	.L130
	cmpl	$1, -48(%rbp)
	jne	.L131
	movl	-44(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$30910, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	32+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -224(%rbp)
	movl	-44(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$30920, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	40+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -216(%rbp)
	movl	-44(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$30930, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	48+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -208(%rbp)
	movl	-44(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$30910, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	8+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -256(%rbp)
	movl	-44(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$30920, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	16+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -248(%rbp)
	movl	-44(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$30930, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	24+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -240(%rbp)
	jmp	.L132
.L131:
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-112(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$30970, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	32+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -224(%rbp)
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-112(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31170, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	40+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -216(%rbp)
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-112(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31370, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	48+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -208(%rbp)
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-112(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$30970, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	8+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -256(%rbp)
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-112(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31170, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	16+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -248(%rbp)
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-112(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31370, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	24+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -240(%rbp)
.L132:
	movl	247264+__BLNK__(%rip), %eax
	cmpl	$1, %eax
	jne	.L133
	movl	345552+__BLNK__(%rip), %eax
	cmpl	$1, %eax
	jne	.L133
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$32173, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	pxor	%xmm0, %xmm0
	movsd	%xmm0, (%rdx,%rax)
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$32373, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	pxor	%xmm0, %xmm0
	movsd	%xmm0, (%rdx,%rax)
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$32573, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	pxor	%xmm0, %xmm0
	movsd	%xmm0, (%rdx,%rax)
.L133:
	leaq	-304(%rbp), %rdx
	leaq	-256(%rbp), %rcx
	leaq	-224(%rbp), %rax
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	cross_
	leaq	-272(%rbp), %r8
	leaq	-264(%rbp), %rdi
	leaq	-232(%rbp), %rcx
	leaq	-304(%rbp), %rdx
	leaq	-256(%rbp), %rsi
	leaq	-224(%rbp), %rax
	movq	%r8, %r9
	movq	%rdi, %r8
	movq	%rax, %rdi
	call	smag_
	leaq	-128(%rbp), %rdi
	leaq	-120(%rbp), %rcx
	leaq	-256(%rbp), %rdx
	leaq	-224(%rbp), %rsi
	leaq	-192(%rbp), %rax
	movq	%rdi, %r8
	movq	%rax, %rdi
	call	dot_
	leaq	-160(%rbp), %rdx
	leaq	-272(%rbp), %rcx
	leaq	-304(%rbp), %rax
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	factor_
	movsd	-232(%rbp), %xmm0
	movq	.LC5(%rip), %xmm1
	andpd	%xmm1, %xmm0
	comisd	.LC14(%rip), %xmm0
	jbe	.L159
	movsd	-120(%rbp), %xmm0
	movsd	-232(%rbp), %xmm1
	divsd	%xmm1, %xmm0
	movsd	%xmm0, -40(%rbp)
	jmp	.L136
.L159:
	pxor	%xmm0, %xmm0
	movsd	%xmm0, -40(%rbp)
.L136:
	movsd	-264(%rbp), %xmm0
	movq	.LC5(%rip), %xmm1
	andpd	%xmm1, %xmm0
	comisd	.LC14(%rip), %xmm0
	jbe	.L137
	movsd	-128(%rbp), %xmm0
	movsd	-264(%rbp), %xmm2
	movapd	%xmm0, %xmm1
	divsd	%xmm2, %xmm1
	movsd	-40(%rbp), %xmm0
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -40(%rbp)
.L137:
	movsd	-40(%rbp), %xmm1
	movsd	.LC13(%rip), %xmm0
	mulsd	%xmm0, %xmm1
	movsd	-160(%rbp), %xmm0
	mulsd	%xmm0, %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	247256+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$32778, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	mulsd	%xmm1, %xmm0
	movsd	257368+__BLNK__(%rip), %xmm2
	movapd	%xmm0, %xmm1
	divsd	%xmm2, %xmm1
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$32173, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addsd	%xmm1, %xmm0
	addq	$32173, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movsd	-40(%rbp), %xmm1
	movsd	.LC13(%rip), %xmm0
	mulsd	%xmm0, %xmm1
	movsd	-152(%rbp), %xmm0
	mulsd	%xmm0, %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	247256+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$32778, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	mulsd	%xmm1, %xmm0
	movsd	257368+__BLNK__(%rip), %xmm2
	movapd	%xmm0, %xmm1
	divsd	%xmm2, %xmm1
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$32373, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addsd	%xmm1, %xmm0
	addq	$32373, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movsd	-40(%rbp), %xmm1
	movsd	.LC13(%rip), %xmm0
	mulsd	%xmm0, %xmm1
	movsd	-144(%rbp), %xmm0
	mulsd	%xmm0, %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	247256+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$32778, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	mulsd	%xmm1, %xmm0
	movsd	257368+__BLNK__(%rip), %xmm2
	movapd	%xmm0, %xmm1
	divsd	%xmm2, %xmm1
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$32573, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addsd	%xmm1, %xmm0
	addq	$32573, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	jmp	.L139
.L130:
	cmpl	$1, -48(%rbp)
	jne	.L140
	movl	-108(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$30940, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	32+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -224(%rbp)
	movl	-108(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$30950, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	40+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -216(%rbp)
	movl	-108(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$30960, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	48+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -208(%rbp)
	movl	-108(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$30940, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	8+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -256(%rbp)
	movl	-108(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$30950, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	16+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -248(%rbp)
	movl	-108(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$30960, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	24+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -240(%rbp)
	jmp	.L141
.L140:
	movl	-108(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-112(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31570, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	32+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -224(%rbp)
	movl	-108(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-112(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31770, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	40+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -216(%rbp)
	movl	-108(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-112(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31970, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	48+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -208(%rbp)
	movl	-108(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-112(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31570, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	8+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -256(%rbp)
	movl	-108(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-112(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31770, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	16+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -248(%rbp)
	movl	-108(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-112(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$31970, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	24+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -240(%rbp)
.L141:
	movl	247264+__BLNK__(%rip), %eax
	cmpl	$1, %eax
	jne	.L142
	movl	345552+__BLNK__(%rip), %eax
	cmpl	$1, %eax
	jne	.L142
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$32173, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	pxor	%xmm0, %xmm0
	movsd	%xmm0, (%rdx,%rax)
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$32373, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	pxor	%xmm0, %xmm0
	movsd	%xmm0, (%rdx,%rax)
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$32573, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	pxor	%xmm0, %xmm0
	movsd	%xmm0, (%rdx,%rax)
.L142:
	leaq	-304(%rbp), %rdx
	leaq	-256(%rbp), %rcx
	leaq	-224(%rbp), %rax
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	cross_
	leaq	-272(%rbp), %r8
	leaq	-264(%rbp), %rdi
	leaq	-232(%rbp), %rcx
	leaq	-304(%rbp), %rdx
	leaq	-256(%rbp), %rsi
	leaq	-224(%rbp), %rax
	movq	%r8, %r9
	movq	%rdi, %r8
	movq	%rax, %rdi
	call	smag_
	leaq	-128(%rbp), %rdi
	leaq	-120(%rbp), %rcx
	leaq	-256(%rbp), %rdx
	leaq	-224(%rbp), %rsi
	leaq	-192(%rbp), %rax
	movq	%rdi, %r8
	movq	%rax, %rdi
	call	dot_
	leaq	-160(%rbp), %rdx
	leaq	-272(%rbp), %rcx
	leaq	-304(%rbp), %rax
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	factor_
	movsd	-232(%rbp), %xmm0
	movq	.LC5(%rip), %xmm1
	andpd	%xmm1, %xmm0
	comisd	.LC14(%rip), %xmm0
	jbe	.L160
	movsd	-120(%rbp), %xmm0
	movsd	-232(%rbp), %xmm1
	divsd	%xmm1, %xmm0
	movsd	%xmm0, -40(%rbp)
	jmp	.L145
.L160:
	pxor	%xmm0, %xmm0
	movsd	%xmm0, -40(%rbp)
.L145:
	movsd	-264(%rbp), %xmm0
	movq	.LC5(%rip), %xmm1
	andpd	%xmm1, %xmm0
	comisd	.LC14(%rip), %xmm0
	jbe	.L146
	movsd	-128(%rbp), %xmm0
	movsd	-264(%rbp), %xmm2
	movapd	%xmm0, %xmm1
	divsd	%xmm2, %xmm1
	movsd	-40(%rbp), %xmm0
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -40(%rbp)
.L146:
	movsd	-40(%rbp), %xmm1
	movsd	.LC13(%rip), %xmm0
	mulsd	%xmm0, %xmm1
	movsd	-160(%rbp), %xmm0
	mulsd	%xmm0, %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	247256+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$32778, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	mulsd	%xmm1, %xmm0
	movsd	257368+__BLNK__(%rip), %xmm2
	movapd	%xmm0, %xmm1
	divsd	%xmm2, %xmm1
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$32173, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addsd	%xmm1, %xmm0
	addq	$32173, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movsd	-40(%rbp), %xmm1
	movsd	.LC13(%rip), %xmm0
	mulsd	%xmm0, %xmm1
	movsd	-152(%rbp), %xmm0
	mulsd	%xmm0, %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	247256+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$32778, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	mulsd	%xmm1, %xmm0
	movsd	257368+__BLNK__(%rip), %xmm2
	movapd	%xmm0, %xmm1
	divsd	%xmm2, %xmm1
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$32373, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addsd	%xmm1, %xmm0
	addq	$32373, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movsd	-40(%rbp), %xmm1
	movsd	.LC13(%rip), %xmm0
	mulsd	%xmm0, %xmm1
	movsd	-144(%rbp), %xmm0
	mulsd	%xmm0, %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	247256+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$32778, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	mulsd	%xmm1, %xmm0
	movsd	257368+__BLNK__(%rip), %xmm2
	movapd	%xmm0, %xmm1
	divsd	%xmm2, %xmm1
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addq	$32573, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	-44(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	salq	$2, %rax
	movq	%rax, %rdx
	movl	-48(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$21, %rax
	addsd	%xmm1, %xmm0
	addq	$32573, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
.L139:
	addl	$1, -48(%rbp)
	jmp	.L148
.L165:
	nop
	addl	$1, -44(%rbp)
	jmp	.L149
.L162:
	nop
	jmp	.L128
.L164:
	nop
.L128:
	movl	345552+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 345552+__BLNK__(%rip)
	jmp	.L150
.L161:
	nop
	nop
	addq	$296, %rsp
	popq	%rbx
	popq	%r12
	popq	%r13
	popq	%rbp
	.cfi_def_cfa 7, 8
	ret
	.cfi_endproc
.LFE5:
	.size	bigsub_, .-bigsub_
	.globl	factor_
	.type	factor_, @function
factor_:
.LFB6:
	.cfi_startproc
	pushq	%rbp
	.cfi_def_cfa_offset 16
	.cfi_offset 6, -16
	movq	%rsp, %rbp
	.cfi_def_cfa_register 6
	movq	%rdi, -8(%rbp)
	movq	%rsi, -16(%rbp)
	movq	%rdx, -24(%rbp)
	movq	-16(%rbp), %rax
	movsd	(%rax), %xmm0
	comisd	.LC15(%rip), %xmm0
	jbe	.L172
	movq	-16(%rbp), %rax
	movsd	(%rax), %xmm0
	movapd	%xmm0, %xmm1
	mulsd	%xmm0, %xmm1
	movq	-8(%rbp), %rax
	movsd	(%rax), %xmm0
	divsd	%xmm1, %xmm0
	movq	-24(%rbp), %rax
	movsd	%xmm0, (%rax)
	movq	-16(%rbp), %rax
	movsd	(%rax), %xmm0
	movapd	%xmm0, %xmm1
	mulsd	%xmm0, %xmm1
	movq	-8(%rbp), %rax
	movsd	8(%rax), %xmm0
	divsd	%xmm1, %xmm0
	movq	-24(%rbp), %rax
	movsd	%xmm0, 8(%rax)
	movq	-16(%rbp), %rax
	movsd	(%rax), %xmm0
	movapd	%xmm0, %xmm1
	mulsd	%xmm0, %xmm1
	movq	-8(%rbp), %rax
	movsd	16(%rax), %xmm0
	divsd	%xmm1, %xmm0
	movq	-24(%rbp), %rax
	movsd	%xmm0, 16(%rax)
	jmp	.L166
.L172:
	movq	-24(%rbp), %rax
	pxor	%xmm0, %xmm0
	movsd	%xmm0, (%rax)
	movq	-24(%rbp), %rax
	pxor	%xmm0, %xmm0
	movsd	%xmm0, 8(%rax)
	movq	-24(%rbp), %rax
	pxor	%xmm0, %xmm0
	movsd	%xmm0, 16(%rax)
	nop
.L166:
	popq	%rbp
	.cfi_def_cfa 7, 8
	ret
	.cfi_endproc
.LFE6:
	.size	factor_, .-factor_
	.globl	dot_
	.type	dot_, @function
dot_:
.LFB7:
	.cfi_startproc
	pushq	%rbp
	.cfi_def_cfa_offset 16
	.cfi_offset 6, -16
	movq	%rsp, %rbp
	.cfi_def_cfa_register 6
	movq	%rdi, -8(%rbp)
	movq	%rsi, -16(%rbp)
	movq	%rdx, -24(%rbp)
	movq	%rcx, -32(%rbp)
	movq	%r8, -40(%rbp)
	movq	-8(%rbp), %rax
	movsd	(%rax), %xmm1
	movq	-16(%rbp), %rax
	movsd	(%rax), %xmm0
	mulsd	%xmm0, %xmm1
	movq	-8(%rbp), %rax
	movsd	8(%rax), %xmm2
	movq	-16(%rbp), %rax
	movsd	8(%rax), %xmm0
	mulsd	%xmm2, %xmm0
	addsd	%xmm0, %xmm1
	movq	-8(%rbp), %rax
	movsd	16(%rax), %xmm2
	movq	-16(%rbp), %rax
	movsd	16(%rax), %xmm0
	mulsd	%xmm2, %xmm0
	addsd	%xmm1, %xmm0
	movq	-32(%rbp), %rax
	movsd	%xmm0, (%rax)
	movq	-8(%rbp), %rax
	movsd	(%rax), %xmm1
	movq	-24(%rbp), %rax
	movsd	(%rax), %xmm0
	mulsd	%xmm0, %xmm1
	movq	-8(%rbp), %rax
	movsd	8(%rax), %xmm2
	movq	-24(%rbp), %rax
	movsd	8(%rax), %xmm0
	mulsd	%xmm2, %xmm0
	addsd	%xmm0, %xmm1
	movq	-8(%rbp), %rax
	movsd	16(%rax), %xmm2
	movq	-24(%rbp), %rax
	movsd	16(%rax), %xmm0
	mulsd	%xmm2, %xmm0
	addsd	%xmm1, %xmm0
	movq	-40(%rbp), %rax
	movsd	%xmm0, (%rax)
	nop
	popq	%rbp
	.cfi_def_cfa 7, 8
	ret
	.cfi_endproc
.LFE7:
	.size	dot_, .-dot_
	.globl	smag_
	.type	smag_, @function
smag_:
.LFB8:
	.cfi_startproc
	pushq	%rbp
	.cfi_def_cfa_offset 16
	.cfi_offset 6, -16
	movq	%rsp, %rbp
	.cfi_def_cfa_register 6
	subq	$48, %rsp
	movq	%rdi, -8(%rbp)
	movq	%rsi, -16(%rbp)
	movq	%rdx, -24(%rbp)
	movq	%rcx, -32(%rbp)
	movq	%r8, -40(%rbp)
	movq	%r9, -48(%rbp)
	movq	-8(%rbp), %rax
	movsd	(%rax), %xmm0
	movapd	%xmm0, %xmm3
	mulsd	%xmm0, %xmm3
	movq	-8(%rbp), %rax
	movsd	8(%rax), %xmm0
	movapd	%xmm0, %xmm2
	mulsd	%xmm0, %xmm2
	movq	-8(%rbp), %rax
	movsd	16(%rax), %xmm0
	movapd	%xmm0, %xmm1
	mulsd	%xmm0, %xmm1
	addsd	%xmm2, %xmm3
	movapd	%xmm3, %xmm0
	addsd	%xmm1, %xmm0
	movq	%xmm0, %rax
	movsd	.LC4(%rip), %xmm0
	movapd	%xmm0, %xmm1
	movq	%rax, %xmm0
	call	pow@PLT
	movq	%xmm0, %rax
	movq	-32(%rbp), %rdx
	movq	%rax, (%rdx)
	movq	-16(%rbp), %rax
	movsd	(%rax), %xmm0
	movapd	%xmm0, %xmm3
	mulsd	%xmm0, %xmm3
	movq	-16(%rbp), %rax
	movsd	8(%rax), %xmm0
	movapd	%xmm0, %xmm2
	mulsd	%xmm0, %xmm2
	movq	-16(%rbp), %rax
	movsd	16(%rax), %xmm0
	movapd	%xmm0, %xmm1
	mulsd	%xmm0, %xmm1
	addsd	%xmm2, %xmm3
	movapd	%xmm3, %xmm0
	addsd	%xmm1, %xmm0
	movq	%xmm0, %rax
	movsd	.LC4(%rip), %xmm0
	movapd	%xmm0, %xmm1
	movq	%rax, %xmm0
	call	pow@PLT
	movq	%xmm0, %rax
	movq	-40(%rbp), %rdx
	movq	%rax, (%rdx)
	movq	-24(%rbp), %rax
	movsd	(%rax), %xmm0
	movapd	%xmm0, %xmm3
	mulsd	%xmm0, %xmm3
	movq	-24(%rbp), %rax
	movsd	8(%rax), %xmm0
	movapd	%xmm0, %xmm2
	mulsd	%xmm0, %xmm2
	movq	-24(%rbp), %rax
	movsd	16(%rax), %xmm0
	movapd	%xmm0, %xmm1
	mulsd	%xmm0, %xmm1
	addsd	%xmm2, %xmm3
	movapd	%xmm3, %xmm0
	addsd	%xmm1, %xmm0
	movq	%xmm0, %rax
	movsd	.LC4(%rip), %xmm0
	movapd	%xmm0, %xmm1
	movq	%rax, %xmm0
	call	pow@PLT
	movq	%xmm0, %rax
	movq	-48(%rbp), %rdx
	movq	%rax, (%rdx)
	nop
	leave
	.cfi_def_cfa 7, 8
	ret
	.cfi_endproc
.LFE8:
	.size	smag_, .-smag_
	.globl	cross_
	.type	cross_, @function
cross_:
.LFB9:
	.cfi_startproc
	pushq	%rbp
	.cfi_def_cfa_offset 16
	.cfi_offset 6, -16
	movq	%rsp, %rbp
	.cfi_def_cfa_register 6
	movq	%rdi, -8(%rbp)
	movq	%rsi, -16(%rbp)
	movq	%rdx, -24(%rbp)
	movq	-8(%rbp), %rax
	movsd	8(%rax), %xmm1
	movq	-16(%rbp), %rax
	movsd	16(%rax), %xmm0
	mulsd	%xmm1, %xmm0
	movq	-16(%rbp), %rax
	movsd	8(%rax), %xmm2
	movq	-8(%rbp), %rax
	movsd	16(%rax), %xmm1
	mulsd	%xmm2, %xmm1
	subsd	%xmm1, %xmm0
	movq	-24(%rbp), %rax
	movsd	%xmm0, (%rax)
	movq	-16(%rbp), %rax
	movsd	(%rax), %xmm1
	movq	-8(%rbp), %rax
	movsd	16(%rax), %xmm0
	mulsd	%xmm1, %xmm0
	movq	-8(%rbp), %rax
	movsd	(%rax), %xmm2
	movq	-16(%rbp), %rax
	movsd	16(%rax), %xmm1
	mulsd	%xmm2, %xmm1
	subsd	%xmm1, %xmm0
	movq	-24(%rbp), %rax
	movsd	%xmm0, 8(%rax)
	movq	-8(%rbp), %rax
	movsd	(%rax), %xmm1
	movq	-16(%rbp), %rax
	movsd	8(%rax), %xmm0
	mulsd	%xmm1, %xmm0
	movq	-16(%rbp), %rax
	movsd	(%rax), %xmm2
	movq	-8(%rbp), %rax
	movsd	8(%rax), %xmm1
	mulsd	%xmm2, %xmm1
	subsd	%xmm1, %xmm0
	movq	-24(%rbp), %rax
	movsd	%xmm0, 16(%rax)
	nop
	popq	%rbp
	.cfi_def_cfa 7, 8
	ret
	.cfi_endproc
.LFE9:
	.size	cross_, .-cross_
	.globl	vpitch_
	.type	vpitch_, @function
vpitch_:
.LFB10:
	.cfi_startproc
	pushq	%rbp
	.cfi_def_cfa_offset 16
	.cfi_offset 6, -16
	movq	%rsp, %rbp
	.cfi_def_cfa_register 6
	pushq	%r12
	pushq	%rbx
	subq	$64, %rsp
	.cfi_offset 12, -24
	.cfi_offset 3, -32
	pxor	%xmm0, %xmm0
	movsd	%xmm0, -48(%rbp)
	pxor	%xmm0, %xmm0
	movsd	%xmm0, 353712+__BLNK__(%rip)
	movl	$0, -36(%rbp)
	movl	__BLNK__(%rip), %r12d
	movl	$1, -28(%rbp)
.L183:
	cmpl	%r12d, -28(%rbp)
	setg	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L185
	pxor	%xmm0, %xmm0
	movsd	%xmm0, -24(%rbp)
	movl	4+__BLNK__(%rip), %ecx
	movl	$1, -32(%rbp)
.L182:
	cmpl	%ecx, -32(%rbp)
	setg	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L186
	addl	$1, -36(%rbp)
	movl	-36(%rbp), %eax
	cltq
	leaq	-1(%rax), %rdi
	movl	-28(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-32(%rbp), %eax
	cltq
	addq	%rdx, %rax
	leaq	-11(%rax), %rsi
	leaq	42892(%rdi), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	leaq	32778(%rsi), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	-28(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-32(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$32778, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	-24(%rbp), %xmm1
	addsd	%xmm1, %xmm0
	movsd	%xmm0, -24(%rbp)
	addl	$1, -32(%rbp)
	jmp	.L182
.L186:
	nop
	movl	-28(%rbp), %eax
	cltq
	leaq	-1(%rax), %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	addq	$30107, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 353320+__BLNK__(%rip)
	call	found_
	movq	345544+__BLNK__(%rip), %rax
	movq	%rax, %xmm0
	call	cos@PLT
	movq	%xmm0, %rbx
	movq	353424+__BLNK__(%rip), %rax
	movq	%rax, %xmm0
	call	sin@PLT
	movapd	%xmm0, %xmm1
	movq	%rbx, %xmm0
	divsd	%xmm1, %xmm0
	movsd	%xmm0, -56(%rbp)
	movsd	-24(%rbp), %xmm0
	mulsd	-56(%rbp), %xmm0
	movsd	%xmm0, -72(%rbp)
	movq	345544+__BLNK__(%rip), %rax
	movq	%rax, %xmm0
	call	sin@PLT
	movq	%xmm0, %rax
	movl	-28(%rbp), %edx
	movslq	%edx, %rdx
	subq	$1, %rdx
	addq	$44004, %rdx
	leaq	0(,%rdx,8), %rcx
	leaq	__BLNK__(%rip), %rdx
	movsd	(%rcx,%rdx), %xmm0
	movq	%rax, %xmm1
	subsd	%xmm0, %xmm1
	movapd	%xmm1, %xmm0
	mulsd	-72(%rbp), %xmm0
	movsd	%xmm0, -64(%rbp)
	movsd	353752+__BLNK__(%rip), %xmm0
	movsd	353328+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	mulsd	-64(%rbp), %xmm0
	movsd	353744+__BLNK__(%rip), %xmm2
	movapd	%xmm0, %xmm1
	divsd	%xmm2, %xmm1
	movsd	353712+__BLNK__(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, 353712+__BLNK__(%rip)
	addl	$1, -28(%rbp)
	jmp	.L183
.L185:
	nop
	movsd	353712+__BLNK__(%rip), %xmm1
	movsd	345568+__BLNK__(%rip), %xmm0
	mulsd	%xmm1, %xmm0
	movsd	%xmm0, 353712+__BLNK__(%rip)
	movsd	353712+__BLNK__(%rip), %xmm1
	movsd	353720+__BLNK__(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, 353728+__BLNK__(%rip)
	call	out_
	nop
	addq	$64, %rsp
	popq	%rbx
	popq	%r12
	popq	%rbp
	.cfi_def_cfa 7, 8
	ret
	.cfi_endproc
.LFE10:
	.size	vpitch_, .-vpitch_
	.globl	ppitch_
	.type	ppitch_, @function
ppitch_:
.LFB11:
	.cfi_startproc
	pushq	%rbp
	.cfi_def_cfa_offset 16
	.cfi_offset 6, -16
	movq	%rsp, %rbp
	.cfi_def_cfa_register 6
	pushq	%r12
	pushq	%rbx
	subq	$32, %rsp
	.cfi_offset 12, -24
	.cfi_offset 3, -32
	pxor	%xmm0, %xmm0
	movsd	%xmm0, 353720+__BLNK__(%rip)
	movl	$0, -28(%rbp)
	movl	__BLNK__(%rip), %ebx
	movl	$1, -20(%rbp)
.L191:
	cmpl	%ebx, -20(%rbp)
	setg	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L193
	movl	4+__BLNK__(%rip), %r12d
	movl	$1, -24(%rbp)
.L190:
	cmpl	%r12d, -24(%rbp)
	setg	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L194
	addl	$1, -28(%rbp)
	movl	-28(%rbp), %eax
	cltq
	leaq	-1(%rax), %rsi
	movl	-20(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-24(%rbp), %eax
	cltq
	addq	%rdx, %rax
	leaq	-11(%rax), %rcx
	leaq	42892(%rsi), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	leaq	32778(%rcx), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	-20(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-24(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$32778, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm3
	movsd	%xmm3, -40(%rbp)
	movq	345544+__BLNK__(%rip), %rax
	movq	%rax, %xmm0
	call	cos@PLT
	movsd	-40(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movsd	353752+__BLNK__(%rip), %xmm0
	movl	-20(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-24(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$30007, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm2
	subsd	%xmm2, %xmm0
	mulsd	%xmm0, %xmm1
	movsd	353720+__BLNK__(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, 353720+__BLNK__(%rip)
	addl	$1, -24(%rbp)
	jmp	.L190
.L194:
	nop
	addl	$1, -20(%rbp)
	jmp	.L191
.L193:
	nop
	movsd	353720+__BLNK__(%rip), %xmm1
	movsd	345568+__BLNK__(%rip), %xmm0
	mulsd	%xmm1, %xmm0
	movsd	%xmm0, 353720+__BLNK__(%rip)
	nop
	addq	$32, %rsp
	popq	%rbx
	popq	%r12
	popq	%rbp
	.cfi_def_cfa 7, 8
	ret
	.cfi_endproc
.LFE11:
	.size	ppitch_, .-ppitch_
	.section	.rodata
.LC16:
	.ascii	"BCROP,BPANEL"
.LC17:
	.ascii	"WEIGHT"
.LC18:
	.ascii	"DELY"
	.text
	.globl	vortex_
	.type	vortex_, @function
vortex_:
.LFB12:
	.cfi_startproc
	pushq	%rbp
	.cfi_def_cfa_offset 16
	.cfi_offset 6, -16
	movq	%rsp, %rbp
	.cfi_def_cfa_register 6
	pushq	%r12
	pushq	%rbx
	subq	$592, %rsp
	.cfi_offset 12, -24
	.cfi_offset 3, -32
	pxor	%xmm0, %xmm0
	movsd	%xmm0, -32(%rbp)
	movl	$0, -44(%rbp)
	movl	__BLNK__(%rip), %r12d
	movl	$1, -36(%rbp)
.L199:
	cmpl	%r12d, -36(%rbp)
	setg	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L201
	pxor	%xmm0, %xmm0
	movsd	%xmm0, -24(%rbp)
	movl	4+__BLNK__(%rip), %ecx
	movl	$1, -40(%rbp)
.L198:
	cmpl	%ecx, -40(%rbp)
	setg	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L202
	addl	$1, -44(%rbp)
	movl	-44(%rbp), %eax
	cltq
	leaq	-1(%rax), %rdi
	movl	-36(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-40(%rbp), %eax
	cltq
	addq	%rdx, %rax
	leaq	-11(%rax), %rsi
	leaq	42892(%rdi), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	leaq	32778(%rsi), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	-36(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-40(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$32778, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	-24(%rbp), %xmm1
	addsd	%xmm1, %xmm0
	movsd	%xmm0, -24(%rbp)
	addl	$1, -40(%rbp)
	jmp	.L198
.L202:
	nop
	movl	-36(%rbp), %eax
	cltq
	leaq	-1(%rax), %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	addq	$30107, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 353320+__BLNK__(%rip)
	call	found_
	movq	345544+__BLNK__(%rip), %rax
	movq	%rax, %xmm0
	call	cos@PLT
	movq	%xmm0, %rbx
	movq	353424+__BLNK__(%rip), %rax
	movq	%rax, %xmm0
	call	sin@PLT
	movapd	%xmm0, %xmm1
	movq	%rbx, %xmm0
	divsd	%xmm1, %xmm0
	movsd	%xmm0, -56(%rbp)
	movsd	-24(%rbp), %xmm0
	mulsd	-56(%rbp), %xmm0
	movsd	%xmm0, -600(%rbp)
	movq	345544+__BLNK__(%rip), %rax
	movq	%rax, %xmm0
	call	sin@PLT
	movq	%xmm0, %rax
	movl	-36(%rbp), %edx
	movslq	%edx, %rdx
	subq	$1, %rdx
	addq	$44004, %rdx
	leaq	0(,%rdx,8), %rcx
	leaq	__BLNK__(%rip), %rdx
	movsd	(%rcx,%rdx), %xmm0
	movq	%rax, %xmm1
	subsd	%xmm0, %xmm1
	movapd	%xmm1, %xmm0
	mulsd	-600(%rbp), %xmm0
	movsd	-32(%rbp), %xmm1
	addsd	%xmm1, %xmm0
	movsd	%xmm0, -32(%rbp)
	addl	$1, -36(%rbp)
	jmp	.L199
.L201:
	nop
	movsd	345568+__BLNK__(%rip), %xmm0
	mulsd	-32(%rbp), %xmm0
	movsd	%xmm0, 352024+__BLNK__(%rip)
	leaq	.LC7(%rip), %rax
	movq	%rax, -584(%rbp)
	movl	$1286, -576(%rbp)
	movl	$128, -592(%rbp)
	movl	$6, -588(%rbp)
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write@PLT
	leaq	-592(%rbp), %rax
	movl	$12, %edx
	leaq	.LC16(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_character_write@PLT
	leaq	-592(%rbp), %rax
	movl	$8, %edx
	leaq	345656+__BLNK__(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_real_write@PLT
	leaq	-592(%rbp), %rax
	movl	$8, %edx
	leaq	353704+__BLNK__(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_real_write@PLT
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write_done@PLT
	movsd	352024+__BLNK__(%rip), %xmm3
	movsd	%xmm3, -600(%rbp)
	movq	345544+__BLNK__(%rip), %rax
	movq	%rax, %xmm0
	call	sin@PLT
	movsd	%xmm0, -608(%rbp)
	movq	345544+__BLNK__(%rip), %rax
	movq	%rax, %xmm0
	call	sin@PLT
	movapd	%xmm0, %xmm4
	mulsd	-608(%rbp), %xmm4
	movsd	%xmm4, -608(%rbp)
	movq	345544+__BLNK__(%rip), %rax
	movq	%rax, %xmm0
	call	cos@PLT
	mulsd	-608(%rbp), %xmm0
	movapd	%xmm0, %xmm1
	movsd	-600(%rbp), %xmm0
	divsd	%xmm1, %xmm0
	movsd	%xmm0, 353440+__BLNK__(%rip)
	leaq	.LC7(%rip), %rax
	movq	%rax, -584(%rbp)
	movl	$1288, -576(%rbp)
	movl	$128, -592(%rbp)
	movl	$6, -588(%rbp)
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write@PLT
	leaq	-592(%rbp), %rax
	movl	$6, %edx
	leaq	.LC17(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_character_write@PLT
	leaq	-592(%rbp), %rax
	movl	$8, %edx
	leaq	345568+__BLNK__(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_real_write@PLT
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write_done@PLT
	leaq	.LC7(%rip), %rax
	movq	%rax, -584(%rbp)
	movl	$1289, -576(%rbp)
	movl	$128, -592(%rbp)
	movl	$6, -588(%rbp)
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write@PLT
	leaq	-592(%rbp), %rax
	movl	$4, %edx
	leaq	.LC18(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_character_write@PLT
	leaq	-592(%rbp), %rax
	movl	$8, %edx
	leaq	262208+__BLNK__(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_real_write@PLT
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write_done@PLT
	nop
	addq	$592, %rsp
	popq	%rbx
	popq	%r12
	popq	%rbp
	.cfi_def_cfa 7, 8
	ret
	.cfi_endproc
.LFE12:
	.size	vortex_, .-vortex_
	.section	.rodata
.LC19:
	.ascii	"(////3X,A27,5X,F9.4)"
.LC20:
	.ascii	"ANGLE OF ATTACK"
.LC21:
	.ascii	"(3X,A27,5X,F9.4)"
.LC22:
	.ascii	"ASPECT RATIO"
.LC23:
	.ascii	"TAPER RATIO, CT/CO"
.LC24:
	.ascii	"NOTCH RATIO, CN/CO"
.LC25:
	.ascii	"LEADING EDGE SWEEP"
.LC27:
	.ascii	"POTENTIAL LIFT COEFFICIENT"
.LC28:
	.ascii	"VORTEX LIFT COEFFICIENT"
.LC29:
	.ascii	"(/,3X,A27,5X,F9.4)"
.LC30:
	.ascii	"TOTAL LIFT COEFFICIENT"
.LC31:
	.ascii	"POTENTIAL PITCHING MOMENT"
.LC32:
	.ascii	"VORTEX PITCHING MOMENT"
.LC33:
	.ascii	"TOTAL PITCHING MOMENT"
.LC34:
	.ascii	"POTENTIAL CONSTANT, KP"
.LC35:
	.ascii	"VORTEX CONSTANT, KV"
	.text
	.globl	out_
	.type	out_, @function
out_:
.LFB13:
	.cfi_startproc
	pushq	%rbp
	.cfi_def_cfa_offset 16
	.cfi_offset 6, -16
	movq	%rsp, %rbp
	.cfi_def_cfa_register 6
	pushq	%rbx
	subq	$584, %rsp
	.cfi_offset 3, -24
	movsd	345656+__BLNK__(%rip), %xmm1
	movsd	345656+__BLNK__(%rip), %xmm0
	mulsd	%xmm1, %xmm0
	movsd	353696+__BLNK__(%rip), %xmm1
	divsd	%xmm1, %xmm0
	movsd	%xmm0, -32(%rbp)
	leaq	.LC7(%rip), %rax
	movq	%rax, -584(%rbp)
	movl	$1347, -576(%rbp)
	leaq	.LC19(%rip), %rax
	movq	%rax, -512(%rbp)
	movq	$20, -504(%rbp)
	movl	$4096, -592(%rbp)
	movl	$9, -588(%rbp)
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write@PLT
	leaq	-592(%rbp), %rax
	movl	$15, %edx
	leaq	.LC20(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_character_write@PLT
	movsd	345544+__BLNK__(%rip), %xmm1
	movsd	.LC2(%rip), %xmm0
	mulsd	%xmm1, %xmm0
	movsd	257368+__BLNK__(%rip), %xmm1
	divsd	%xmm1, %xmm0
	movsd	%xmm0, -40(%rbp)
	leaq	-40(%rbp), %rcx
	leaq	-592(%rbp), %rax
	movl	$8, %edx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_real_write@PLT
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write_done@PLT
	leaq	.LC7(%rip), %rax
	movq	%rax, -584(%rbp)
	movl	$1348, -576(%rbp)
	leaq	.LC21(%rip), %rax
	movq	%rax, -512(%rbp)
	movq	$16, -504(%rbp)
	movl	$4096, -592(%rbp)
	movl	$9, -588(%rbp)
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write@PLT
	leaq	-592(%rbp), %rax
	movl	$12, %edx
	leaq	.LC22(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_character_write@PLT
	leaq	-32(%rbp), %rcx
	leaq	-592(%rbp), %rax
	movl	$8, %edx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_real_write@PLT
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write_done@PLT
	leaq	.LC7(%rip), %rax
	movq	%rax, -584(%rbp)
	movl	$1349, -576(%rbp)
	leaq	.LC21(%rip), %rax
	movq	%rax, -512(%rbp)
	movq	$16, -504(%rbp)
	movl	$4096, -592(%rbp)
	movl	$9, -588(%rbp)
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write@PLT
	leaq	-592(%rbp), %rax
	movl	$18, %edx
	leaq	.LC23(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_character_write@PLT
	leaq	-592(%rbp), %rax
	movl	$8, %edx
	leaq	263128+__BLNK__(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_real_write@PLT
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write_done@PLT
	leaq	.LC7(%rip), %rax
	movq	%rax, -584(%rbp)
	movl	$1350, -576(%rbp)
	leaq	.LC21(%rip), %rax
	movq	%rax, -512(%rbp)
	movq	$16, -504(%rbp)
	movl	$4096, -592(%rbp)
	movl	$9, -588(%rbp)
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write@PLT
	leaq	-592(%rbp), %rax
	movl	$18, %edx
	leaq	.LC24(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_character_write@PLT
	leaq	-592(%rbp), %rax
	movl	$8, %edx
	leaq	263120+__BLNK__(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_real_write@PLT
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write_done@PLT
	movl	352192+__BLNK__(%rip), %ebx
	movl	$1, -20(%rbp)
.L205:
	cmpl	%ebx, -20(%rbp)
	setg	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L207
	leaq	.LC7(%rip), %rax
	movq	%rax, -584(%rbp)
	movl	$1352, -576(%rbp)
	leaq	.LC21(%rip), %rax
	movq	%rax, -512(%rbp)
	movq	$16, -504(%rbp)
	movl	$4096, -592(%rbp)
	movl	$9, -588(%rbp)
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write@PLT
	leaq	-592(%rbp), %rax
	movl	$18, %edx
	leaq	.LC25(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_character_write@PLT
	movl	-20(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$44044, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movsd	.LC2(%rip), %xmm0
	mulsd	%xmm1, %xmm0
	movsd	257368+__BLNK__(%rip), %xmm2
	movapd	%xmm0, %xmm1
	divsd	%xmm2, %xmm1
	movsd	.LC26(%rip), %xmm0
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -48(%rbp)
	leaq	-48(%rbp), %rcx
	leaq	-592(%rbp), %rax
	movl	$8, %edx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_real_write@PLT
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write_done@PLT
	addl	$1, -20(%rbp)
	jmp	.L205
.L207:
	nop
	leaq	.LC7(%rip), %rax
	movq	%rax, -584(%rbp)
	movl	$1354, -576(%rbp)
	leaq	.LC19(%rip), %rax
	movq	%rax, -512(%rbp)
	movq	$20, -504(%rbp)
	movl	$4096, -592(%rbp)
	movl	$9, -588(%rbp)
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write@PLT
	leaq	-592(%rbp), %rax
	movl	$26, %edx
	leaq	.LC27(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_character_write@PLT
	leaq	-592(%rbp), %rax
	movl	$8, %edx
	leaq	345536+__BLNK__(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_real_write@PLT
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write_done@PLT
	leaq	.LC7(%rip), %rax
	movq	%rax, -584(%rbp)
	movl	$1355, -576(%rbp)
	leaq	.LC21(%rip), %rax
	movq	%rax, -512(%rbp)
	movq	$16, -504(%rbp)
	movl	$4096, -592(%rbp)
	movl	$9, -588(%rbp)
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write@PLT
	leaq	-592(%rbp), %rax
	movl	$23, %edx
	leaq	.LC28(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_character_write@PLT
	leaq	-592(%rbp), %rax
	movl	$8, %edx
	leaq	352024+__BLNK__(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_real_write@PLT
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write_done@PLT
	leaq	.LC7(%rip), %rax
	movq	%rax, -584(%rbp)
	movl	$1356, -576(%rbp)
	leaq	.LC29(%rip), %rax
	movq	%rax, -512(%rbp)
	movq	$18, -504(%rbp)
	movl	$4096, -592(%rbp)
	movl	$9, -588(%rbp)
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write@PLT
	leaq	-592(%rbp), %rax
	movl	$22, %edx
	leaq	.LC30(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_character_write@PLT
	movsd	352024+__BLNK__(%rip), %xmm1
	movsd	345536+__BLNK__(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, -56(%rbp)
	leaq	-56(%rbp), %rcx
	leaq	-592(%rbp), %rax
	movl	$8, %edx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_real_write@PLT
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write_done@PLT
	leaq	.LC7(%rip), %rax
	movq	%rax, -584(%rbp)
	movl	$1358, -576(%rbp)
	leaq	.LC19(%rip), %rax
	movq	%rax, -512(%rbp)
	movq	$20, -504(%rbp)
	movl	$4096, -592(%rbp)
	movl	$9, -588(%rbp)
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write@PLT
	leaq	-592(%rbp), %rax
	movl	$25, %edx
	leaq	.LC31(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_character_write@PLT
	leaq	-592(%rbp), %rax
	movl	$8, %edx
	leaq	353720+__BLNK__(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_real_write@PLT
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write_done@PLT
	leaq	.LC7(%rip), %rax
	movq	%rax, -584(%rbp)
	movl	$1359, -576(%rbp)
	leaq	.LC21(%rip), %rax
	movq	%rax, -512(%rbp)
	movq	$16, -504(%rbp)
	movl	$4096, -592(%rbp)
	movl	$9, -588(%rbp)
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write@PLT
	leaq	-592(%rbp), %rax
	movl	$22, %edx
	leaq	.LC32(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_character_write@PLT
	leaq	-592(%rbp), %rax
	movl	$8, %edx
	leaq	353712+__BLNK__(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_real_write@PLT
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write_done@PLT
	leaq	.LC7(%rip), %rax
	movq	%rax, -584(%rbp)
	movl	$1360, -576(%rbp)
	leaq	.LC29(%rip), %rax
	movq	%rax, -512(%rbp)
	movq	$18, -504(%rbp)
	movl	$4096, -592(%rbp)
	movl	$9, -588(%rbp)
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write@PLT
	leaq	-592(%rbp), %rax
	movl	$21, %edx
	leaq	.LC33(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_character_write@PLT
	leaq	-592(%rbp), %rax
	movl	$8, %edx
	leaq	353728+__BLNK__(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_real_write@PLT
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write_done@PLT
	leaq	.LC7(%rip), %rax
	movq	%rax, -584(%rbp)
	movl	$1362, -576(%rbp)
	leaq	.LC19(%rip), %rax
	movq	%rax, -512(%rbp)
	movq	$20, -504(%rbp)
	movl	$4096, -592(%rbp)
	movl	$9, -588(%rbp)
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write@PLT
	leaq	-592(%rbp), %rax
	movl	$22, %edx
	leaq	.LC34(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_character_write@PLT
	leaq	-592(%rbp), %rax
	movl	$8, %edx
	leaq	353432+__BLNK__(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_real_write@PLT
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write_done@PLT
	leaq	.LC7(%rip), %rax
	movq	%rax, -584(%rbp)
	movl	$1363, -576(%rbp)
	leaq	.LC21(%rip), %rax
	movq	%rax, -512(%rbp)
	movq	$16, -504(%rbp)
	movl	$4096, -592(%rbp)
	movl	$9, -588(%rbp)
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write@PLT
	leaq	-592(%rbp), %rax
	movl	$19, %edx
	leaq	.LC35(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_character_write@PLT
	leaq	-592(%rbp), %rax
	movl	$8, %edx
	leaq	353440+__BLNK__(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_real_write@PLT
	leaq	-592(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write_done@PLT
	nop
	movq	-8(%rbp), %rbx
	leave
	.cfi_def_cfa 7, 8
	ret
	.cfi_endproc
.LFE13:
	.size	out_, .-out_
	.globl	found_
	.type	found_, @function
found_:
.LFB14:
	.cfi_startproc
	pushq	%rbp
	.cfi_def_cfa_offset 16
	.cfi_offset 6, -16
	movq	%rsp, %rbp
	.cfi_def_cfa_register 6
	pushq	%rbx
	subq	$56, %rsp
	.cfi_offset 3, -24
	movsd	352120+__BLNK__(%rip), %xmm0
	movsd	353320+__BLNK__(%rip), %xmm1
	comisd	%xmm1, %xmm0
	setnb	%al
	movzbl	%al, %edx
	movsd	352120+__BLNK__(%rip), %xmm0
	movsd	353320+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movapd	%xmm0, %xmm1
	movsd	.LC14(%rip), %xmm0
	comisd	%xmm1, %xmm0
	seta	%al
	movzbl	%al, %eax
	orl	%edx, %eax
	testl	%eax, %eax
	je	.L209
	movsd	353320+__BLNK__(%rip), %xmm2
	movsd	%xmm2, -56(%rbp)
	movq	352352+__BLNK__(%rip), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movapd	%xmm0, %xmm1
	movsd	-56(%rbp), %xmm0
	divsd	%xmm1, %xmm0
	movsd	%xmm0, 353328+__BLNK__(%rip)
	movsd	352352+__BLNK__(%rip), %xmm0
	movsd	%xmm0, 353424+__BLNK__(%rip)
	jmp	.L208
.L209:
	movsd	.LC1(%rip), %xmm0
	movsd	%xmm0, -24(%rbp)
	movl	$1, -32(%rbp)
.L221:
	movsd	.LC36(%rip), %xmm0
	comisd	-24(%rbp), %xmm0
	seta	%al
	movzbl	%al, %eax
	xorl	$1, %eax
	testl	%eax, %eax
	jne	.L226
	addl	$1, -32(%rbp)
	movl	-32(%rbp), %eax
	subl	$1, %eax
	movl	%eax, -44(%rbp)
	movl	352112+__BLNK__(%rip), %eax
	cmpl	%eax, -32(%rbp)
	jg	.L212
	movl	-32(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$44015, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, -40(%rbp)
	jmp	.L213
.L212:
	movsd	345656+__BLNK__(%rip), %xmm0
	movsd	%xmm0, -40(%rbp)
.L213:
	movsd	353320+__BLNK__(%rip), %xmm1
	movsd	-40(%rbp), %xmm0
	comisd	%xmm1, %xmm0
	jb	.L214
	movl	-44(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$44015, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movsd	353320+__BLNK__(%rip), %xmm0
	comisd	%xmm1, %xmm0
	jbe	.L214
	movsd	.LC37(%rip), %xmm0
	movsd	%xmm0, -24(%rbp)
	movl	-32(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$44044, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 353424+__BLNK__(%rip)
	movl	-44(%rbp), %ebx
	movl	$1, -28(%rbp)
.L220:
	cmpl	%ebx, -28(%rbp)
	setg	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L227
	movl	-28(%rbp), %eax
	subl	$1, %eax
	movl	%eax, -48(%rbp)
	cmpl	$1, -28(%rbp)
	jne	.L218
	movsd	352120+__BLNK__(%rip), %xmm3
	movsd	%xmm3, -56(%rbp)
	movq	352352+__BLNK__(%rip), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movapd	%xmm0, %xmm1
	movsd	-56(%rbp), %xmm0
	divsd	%xmm1, %xmm0
	movsd	%xmm0, 353328+__BLNK__(%rip)
	jmp	.L219
.L218:
	movl	-28(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$44015, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	-48(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$44015, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -56(%rbp)
	movl	-28(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$44044, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	-56(%rbp), %xmm1
	divsd	%xmm0, %xmm1
	movsd	353328+__BLNK__(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, 353328+__BLNK__(%rip)
.L219:
	addl	$1, -28(%rbp)
	jmp	.L220
.L227:
	nop
	movsd	353320+__BLNK__(%rip), %xmm0
	movl	-44(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$44015, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -56(%rbp)
	movl	-32(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$44044, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	-56(%rbp), %xmm1
	divsd	%xmm0, %xmm1
	movsd	353328+__BLNK__(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, 353328+__BLNK__(%rip)
.L214:
	jmp	.L221
.L226:
	nop
	nop
.L208:
	movq	-8(%rbp), %rbx
	leave
	.cfi_def_cfa 7, 8
	ret
	.cfi_endproc
.LFE14:
	.size	found_, .-found_
	.section	.rodata
.LC38:
	.ascii	"NUMT(ITECT),ITECT"
	.text
	.globl	flapte_
	.type	flapte_, @function
flapte_:
.LFB15:
	.cfi_startproc
	pushq	%rbp
	.cfi_def_cfa_offset 16
	.cfi_offset 6, -16
	movq	%rsp, %rbp
	.cfi_def_cfa_register 6
	pushq	%r13
	pushq	%r12
	pushq	%rbx
	subq	$616, %rsp
	.cfi_offset 13, -24
	.cfi_offset 12, -32
	.cfi_offset 3, -40
	movl	$0, -88(%rbp)
	movl	351864+__BLNK__(%rip), %ebx
	movl	$1, 350960+__BLNK__(%rip)
.L232:
	movl	350960+__BLNK__(%rip), %eax
	cmpl	%eax, %ebx
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L275
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$87815, %rax
	leaq	0(,%rax,4), %rdx
	leaq	__BLNK__(%rip), %rax
	movl	(%rdx,%rax), %eax
	cmpl	$1, %eax
	jne	.L230
	movl	-88(%rbp), %eax
	addl	$1, %eax
	movl	%eax, -88(%rbp)
	movl	-88(%rbp), %eax
	cltq
	leaq	-1(%rax), %rdx
	movl	350960+__BLNK__(%rip), %eax
	addq	$87994, %rdx
	leaq	0(,%rdx,4), %rcx
	leaq	__BLNK__(%rip), %rdx
	movl	%eax, (%rcx,%rdx)
.L230:
	movl	-88(%rbp), %eax
	testl	%eax, %eax
	jle	.L231
	leaq	.LC7(%rip), %rax
	movq	%rax, -616(%rbp)
	movl	$517, -608(%rbp)
	movl	$128, -624(%rbp)
	movl	$6, -620(%rbp)
	leaq	-624(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write@PLT
	leaq	-624(%rbp), %rax
	movl	$17, %edx
	leaq	.LC38(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_character_write@PLT
	movl	-88(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$87994, %rax
	leaq	0(,%rax,4), %rdx
	leaq	__BLNK__(%rip), %rax
	leaq	(%rdx,%rax), %rcx
	leaq	-624(%rbp), %rax
	movl	$4, %edx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_integer_write@PLT
	leaq	-88(%rbp), %rcx
	leaq	-624(%rbp), %rax
	movl	$4, %edx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_integer_write@PLT
	leaq	-624(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write_done@PLT
.L231:
	movl	350960+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 350960+__BLNK__(%rip)
	jmp	.L232
.L275:
	nop
	movl	-88(%rbp), %eax
	testl	%eax, %eax
	je	.L276
	movl	-88(%rbp), %ebx
	movl	$1, -36(%rbp)
.L266:
	cmpl	%ebx, -36(%rbp)
	setg	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L277
	movl	-36(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$87994, %rax
	leaq	0(,%rax,4), %rdx
	leaq	__BLNK__(%rip), %rax
	movl	(%rdx,%rax), %eax
	movl	%eax, 350960+__BLNK__(%rip)
	movl	350960+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, -60(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$87946, %rax
	leaq	0(,%rax,4), %rdx
	leaq	__BLNK__(%rip), %rax
	movl	(%rdx,%rax), %eax
	cmpl	$1, %eax
	jne	.L235
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43943, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43923, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -632(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43963, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	-632(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43913, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, -48(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43943, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, -56(%rbp)
	jmp	.L236
.L235:
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43913, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm4
	movsd	%xmm4, -632(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43943, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43923, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -640(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43963, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	mulsd	-640(%rbp), %xmm0
	addsd	-632(%rbp), %xmm0
	movsd	%xmm0, -48(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43933, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm6
	movsd	%xmm6, -632(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43963, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	mulsd	-632(%rbp), %xmm0
	movsd	%xmm0, -632(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43963, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	mulsd	-632(%rbp), %xmm0
	movsd	-48(%rbp), %xmm1
	addsd	%xmm1, %xmm0
	movsd	%xmm0, -48(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43963, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	%xmm0, -632(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43963, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	-632(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movsd	.LC1(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movapd	%xmm0, %xmm1
	movsd	-48(%rbp), %xmm0
	divsd	%xmm1, %xmm0
	movsd	%xmm0, -48(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43943, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm7
	movsd	%xmm7, -632(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43933, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	subsd	-48(%rbp), %xmm0
	movsd	%xmm0, -640(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43963, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	mulsd	-640(%rbp), %xmm0
	addsd	-632(%rbp), %xmm0
	movsd	%xmm0, -56(%rbp)
.L236:
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$87956, %rax
	leaq	0(,%rax,4), %rdx
	leaq	__BLNK__(%rip), %rax
	movl	(%rdx,%rax), %eax
	cmpl	$1, %eax
	jne	.L237
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43923, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 351968+__BLNK__(%rip)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43913, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm3
	movsd	%xmm3, -632(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43923, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43943, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -640(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43953, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	mulsd	-640(%rbp), %xmm0
	addsd	-632(%rbp), %xmm0
	movsd	%xmm0, 351960+__BLNK__(%rip)
	jmp	.L238
.L237:
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43923, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43943, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -632(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43953, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	-632(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43933, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, 351960+__BLNK__(%rip)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43913, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm2
	movsd	%xmm2, -632(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43963, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	mulsd	-632(%rbp), %xmm0
	movsd	%xmm0, -632(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43953, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	-632(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movsd	351960+__BLNK__(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, 351960+__BLNK__(%rip)
	movsd	351960+__BLNK__(%rip), %xmm3
	movsd	%xmm3, -632(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43963, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	%xmm0, -640(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43953, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	-640(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movsd	.LC1(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movapd	%xmm0, %xmm1
	movsd	-632(%rbp), %xmm0
	divsd	%xmm1, %xmm0
	movsd	%xmm0, 351960+__BLNK__(%rip)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43923, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm4
	movsd	%xmm4, -632(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43913, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	351960+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -640(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43963, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	mulsd	-640(%rbp), %xmm0
	addsd	-632(%rbp), %xmm0
	movsd	%xmm0, 351968+__BLNK__(%rip)
.L238:
	movl	__BLNK__(%rip), %r12d
	movl	$1, 247260+__BLNK__(%rip)
.L265:
	movl	247260+__BLNK__(%rip), %eax
	cmpl	%eax, %r12d
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L278
	movl	4+__BLNK__(%rip), %r13d
	movl	$1, 263024+__BLNK__(%rip)
.L264:
	movl	263024+__BLNK__(%rip), %eax
	cmpl	%eax, %r13d
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L279
	movl	$1, 351952+__BLNK__(%rip)
.L263:
	movl	351952+__BLNK__(%rip), %eax
	cmpl	$5, %eax
	setg	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L280
	movl	351952+__BLNK__(%rip), %eax
	cmpl	$1, %eax
	jne	.L242
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$30007, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 350840+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$30107, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 350848+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$30207, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 350856+__BLNK__(%rip)
.L242:
	movl	351952+__BLNK__(%rip), %eax
	cmpl	$2, %eax
	jne	.L243
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43208, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 350840+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43408, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 350848+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43608, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 350856+__BLNK__(%rip)
.L243:
	movl	351952+__BLNK__(%rip), %eax
	cmpl	$3, %eax
	jne	.L244
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43308, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 350840+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43508, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 350848+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43708, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 350856+__BLNK__(%rip)
.L244:
	movl	351952+__BLNK__(%rip), %eax
	cmpl	$4, %eax
	jne	.L245
	movl	263024+__BLNK__(%rip), %eax
	cmpl	$5, %eax
	jne	.L245
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$30910, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 350840+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$30920, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 350848+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$30930, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 350856+__BLNK__(%rip)
.L245:
	movl	351952+__BLNK__(%rip), %eax
	cmpl	$5, %eax
	jne	.L246
	movl	263024+__BLNK__(%rip), %eax
	cmpl	$5, %eax
	jne	.L246
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$30940, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 350840+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$30950, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 350848+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$30960, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 350856+__BLNK__(%rip)
.L246:
	movsd	350848+__BLNK__(%rip), %xmm0
	subsd	-56(%rbp), %xmm0
	movsd	%xmm0, -632(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43963, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	mulsd	-632(%rbp), %xmm0
	movsd	-48(%rbp), %xmm1
	addsd	%xmm1, %xmm0
	movsd	%xmm0, -72(%rbp)
	movsd	350840+__BLNK__(%rip), %xmm0
	comisd	-72(%rbp), %xmm0
	jb	.L247
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$87946, %rax
	leaq	0(,%rax,4), %rdx
	leaq	__BLNK__(%rip), %rax
	movl	(%rdx,%rax), %eax
	cmpl	$1, %eax
	jne	.L249
	movsd	350848+__BLNK__(%rip), %xmm0
	comisd	-56(%rbp), %xmm0
	jb	.L247
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$87956, %rax
	leaq	0(,%rax,4), %rdx
	leaq	__BLNK__(%rip), %rax
	movl	(%rdx,%rax), %eax
	cmpl	$1, %eax
	jne	.L251
	movsd	350848+__BLNK__(%rip), %xmm1
	movsd	351968+__BLNK__(%rip), %xmm0
	comisd	%xmm1, %xmm0
	jb	.L247
	call	perpte_
	movl	$1, -84(%rbp)
	jmp	.L247
.L251:
	movsd	351960+__BLNK__(%rip), %xmm0
	movsd	350840+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -632(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43963, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	-632(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movsd	351968+__BLNK__(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, -80(%rbp)
	movsd	350848+__BLNK__(%rip), %xmm1
	movsd	-80(%rbp), %xmm0
	comisd	%xmm1, %xmm0
	jb	.L247
	call	perpte_
	movl	$1, -84(%rbp)
	jmp	.L247
.L249:
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43943, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm7
	movsd	%xmm7, -632(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43933, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	350840+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -640(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43963, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	mulsd	-640(%rbp), %xmm0
	addsd	-632(%rbp), %xmm0
	movsd	%xmm0, -80(%rbp)
	movsd	350848+__BLNK__(%rip), %xmm0
	comisd	-80(%rbp), %xmm0
	jb	.L247
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$87956, %rax
	leaq	0(,%rax,4), %rdx
	leaq	__BLNK__(%rip), %rax
	movl	(%rdx,%rax), %eax
	cmpl	$1, %eax
	jne	.L255
	movsd	350848+__BLNK__(%rip), %xmm1
	movsd	351968+__BLNK__(%rip), %xmm0
	comisd	%xmm1, %xmm0
	jb	.L247
	call	perpte_
	movl	$1, -84(%rbp)
	jmp	.L247
.L255:
	movsd	351960+__BLNK__(%rip), %xmm0
	movsd	350840+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -632(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43963, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	-632(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movsd	351968+__BLNK__(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, -80(%rbp)
	movsd	350848+__BLNK__(%rip), %xmm1
	movsd	-80(%rbp), %xmm0
	comisd	%xmm1, %xmm0
	jb	.L247
	call	perpte_
	movl	$1, -84(%rbp)
.L247:
	movl	351952+__BLNK__(%rip), %eax
	cmpl	$1, %eax
	jne	.L258
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	movsd	350856+__BLNK__(%rip), %xmm0
	addq	$30207, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
.L258:
	movl	351952+__BLNK__(%rip), %eax
	cmpl	$2, %eax
	jne	.L259
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	movsd	350856+__BLNK__(%rip), %xmm0
	addq	$43608, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
.L259:
	movl	351952+__BLNK__(%rip), %eax
	cmpl	$3, %eax
	jne	.L260
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	movsd	350856+__BLNK__(%rip), %xmm0
	addq	$43708, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
.L260:
	movl	351952+__BLNK__(%rip), %eax
	cmpl	$4, %eax
	jne	.L261
	movl	263024+__BLNK__(%rip), %eax
	cmpl	$5, %eax
	jne	.L261
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	movsd	350856+__BLNK__(%rip), %xmm0
	addq	$30930, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
.L261:
	movl	351952+__BLNK__(%rip), %eax
	cmpl	$5, %eax
	jne	.L262
	movl	263024+__BLNK__(%rip), %eax
	cmpl	$5, %eax
	jne	.L262
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	movsd	350856+__BLNK__(%rip), %xmm0
	addq	$30960, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
.L262:
	movl	351952+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 351952+__BLNK__(%rip)
	jmp	.L263
.L280:
	nop
	movl	263024+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 263024+__BLNK__(%rip)
	jmp	.L264
.L279:
	nop
	movl	247260+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 247260+__BLNK__(%rip)
	jmp	.L265
.L278:
	nop
	addl	$1, -36(%rbp)
	jmp	.L266
.L277:
	nop
	nop
.L276:
	nop
	addq	$616, %rsp
	popq	%rbx
	popq	%r12
	popq	%r13
	popq	%rbp
	.cfi_def_cfa 7, 8
	ret
	.cfi_endproc
.LFE15:
	.size	flapte_, .-flapte_
	.globl	perpte_
	.type	perpte_, @function
perpte_:
.LFB16:
	.cfi_startproc
	pushq	%rbp
	.cfi_def_cfa_offset 16
	.cfi_offset 6, -16
	movq	%rsp, %rbp
	.cfi_def_cfa_register 6
	subq	$32, %rsp
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43913, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm7
	movsd	%xmm7, -24(%rbp)
	movsd	350848+__BLNK__(%rip), %xmm0
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43923, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -32(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43963, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	mulsd	-32(%rbp), %xmm0
	addsd	-24(%rbp), %xmm0
	movsd	%xmm0, 350824+__BLNK__(%rip)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43963, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	350840+__BLNK__(%rip), %xmm1
	mulsd	%xmm1, %xmm0
	movsd	%xmm0, -24(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43963, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	-24(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movsd	350824+__BLNK__(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, 350824+__BLNK__(%rip)
	movsd	350824+__BLNK__(%rip), %xmm4
	movsd	%xmm4, -24(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43963, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	%xmm0, -32(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43963, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	-32(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movsd	.LC1(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movapd	%xmm0, %xmm1
	movsd	-24(%rbp), %xmm0
	divsd	%xmm1, %xmm0
	movsd	%xmm0, 350824+__BLNK__(%rip)
	movsd	350840+__BLNK__(%rip), %xmm0
	movsd	350824+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -24(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43963, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	-24(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movsd	350848+__BLNK__(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, 350832+__BLNK__(%rip)
	movsd	350840+__BLNK__(%rip), %xmm0
	movsd	350824+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movapd	%xmm0, %xmm1
	mulsd	%xmm0, %xmm1
	movsd	350848+__BLNK__(%rip), %xmm0
	movsd	350832+__BLNK__(%rip), %xmm2
	subsd	%xmm2, %xmm0
	mulsd	%xmm0, %xmm0
	addsd	%xmm1, %xmm0
	movq	%xmm0, %rax
	movsd	.LC4(%rip), %xmm0
	movapd	%xmm0, %xmm1
	movq	%rax, %xmm0
	call	pow@PLT
	movq	%xmm0, %rax
	movq	%rax, -8(%rbp)
	movsd	350856+__BLNK__(%rip), %xmm5
	movsd	%xmm5, -24(%rbp)
	movq	262192+__BLNK__(%rip), %rax
	movq	%rax, %xmm0
	call	cos@PLT
	movq	%xmm0, %rax
	movq	%rax, %xmm3
	mulsd	-8(%rbp), %xmm3
	movsd	%xmm3, -32(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43984, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	sin@PLT
	movsd	-32(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movsd	-24(%rbp), %xmm0
	subsd	%xmm1, %xmm0
	movsd	%xmm0, 350856+__BLNK__(%rip)
	movl	351952+__BLNK__(%rip), %eax
	cmpl	$1, %eax
	jne	.L284
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$44222, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm6
	movsd	%xmm6, -24(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43984, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	%xmm0, -32(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43963, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	cos@PLT
	movsd	-32(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	movsd	-24(%rbp), %xmm0
	subsd	%xmm1, %xmm0
	addq	$44222, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	nop
.L284:
	nop
	leave
	.cfi_def_cfa 7, 8
	ret
	.cfi_endproc
.LFE16:
	.size	perpte_, .-perpte_
	.section	.rodata
.LC39:
	.ascii	"NUML(LECT),LECT"
	.text
	.globl	flaple_
	.type	flaple_, @function
flaple_:
.LFB17:
	.cfi_startproc
	pushq	%rbp
	.cfi_def_cfa_offset 16
	.cfi_offset 6, -16
	movq	%rsp, %rbp
	.cfi_def_cfa_register 6
	pushq	%r13
	pushq	%r12
	pushq	%rbx
	subq	$616, %rsp
	.cfi_offset 13, -24
	.cfi_offset 12, -32
	.cfi_offset 3, -40
	movl	$0, -92(%rbp)
	movl	351128+__BLNK__(%rip), %ebx
	movl	$1, 350960+__BLNK__(%rip)
.L288:
	movl	350960+__BLNK__(%rip), %eax
	cmpl	%eax, %ebx
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L341
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$87762, %rax
	leaq	0(,%rax,4), %rdx
	leaq	__BLNK__(%rip), %rax
	movl	(%rdx,%rax), %eax
	cmpl	$1, %eax
	jne	.L287
	movl	-92(%rbp), %eax
	addl	$1, %eax
	movl	%eax, -92(%rbp)
	movl	-92(%rbp), %eax
	cltq
	leaq	-1(%rax), %rdx
	movl	350960+__BLNK__(%rip), %eax
	addq	$87772, %rdx
	leaq	0(,%rdx,4), %rcx
	leaq	__BLNK__(%rip), %rdx
	movl	%eax, (%rcx,%rdx)
	leaq	.LC7(%rip), %rax
	movq	%rax, -616(%rbp)
	movl	$370, -608(%rbp)
	movl	$128, -624(%rbp)
	movl	$6, -620(%rbp)
	leaq	-624(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write@PLT
	leaq	-624(%rbp), %rax
	movl	$15, %edx
	leaq	.LC39(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_character_write@PLT
	movl	-92(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$87772, %rax
	leaq	0(,%rax,4), %rdx
	leaq	__BLNK__(%rip), %rax
	leaq	(%rdx,%rax), %rcx
	leaq	-624(%rbp), %rax
	movl	$4, %edx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_integer_write@PLT
	leaq	-92(%rbp), %rcx
	leaq	-624(%rbp), %rax
	movl	$4, %edx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_integer_write@PLT
	leaq	-624(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write_done@PLT
.L287:
	movl	350960+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 350960+__BLNK__(%rip)
	jmp	.L288
.L341:
	nop
	movl	-92(%rbp), %eax
	testl	%eax, %eax
	je	.L342
	movl	-92(%rbp), %ebx
	movl	$1, -52(%rbp)
.L324:
	cmpl	%ebx, -52(%rbp)
	setg	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L343
	movl	-52(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$87772, %rax
	leaq	0(,%rax,4), %rdx
	leaq	__BLNK__(%rip), %rax
	movl	(%rdx,%rax), %eax
	movl	%eax, 350960+__BLNK__(%rip)
	movl	350960+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, -56(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43843, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43823, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -632(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43860, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	-632(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43813, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, 350864+__BLNK__(%rip)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43833, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm2
	movsd	%xmm2, -632(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43860, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	mulsd	-632(%rbp), %xmm0
	movsd	%xmm0, -632(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43860, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	-632(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movsd	350864+__BLNK__(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, 350864+__BLNK__(%rip)
	movsd	350864+__BLNK__(%rip), %xmm2
	movsd	%xmm2, -632(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43860, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	%xmm0, -640(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43860, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	-640(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movsd	.LC1(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movapd	%xmm0, %xmm1
	movsd	-632(%rbp), %xmm0
	divsd	%xmm1, %xmm0
	movsd	%xmm0, 350864+__BLNK__(%rip)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43823, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm3
	movsd	%xmm3, -632(%rbp)
	movsd	350864+__BLNK__(%rip), %xmm0
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43813, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -640(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43860, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	-640(%rbp), %xmm1
	divsd	%xmm0, %xmm1
	movsd	-632(%rbp), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, 350872+__BLNK__(%rip)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43823, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43843, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -632(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43813, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm3
	movsd	%xmm3, -640(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43860, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	mulsd	-640(%rbp), %xmm0
	addsd	-632(%rbp), %xmm0
	movsd	%xmm0, -40(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43833, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm4
	movsd	%xmm4, -632(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43892, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	mulsd	-632(%rbp), %xmm0
	movsd	-40(%rbp), %xmm1
	addsd	%xmm1, %xmm0
	movsd	%xmm0, -40(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43860, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	%xmm0, -632(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43892, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	addsd	-632(%rbp), %xmm0
	movapd	%xmm0, %xmm1
	movsd	-40(%rbp), %xmm0
	divsd	%xmm1, %xmm0
	movsd	%xmm0, -40(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43823, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm6
	movsd	%xmm6, -632(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43813, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	subsd	-40(%rbp), %xmm0
	movsd	%xmm0, -640(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43860, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	mulsd	-640(%rbp), %xmm0
	addsd	-632(%rbp), %xmm0
	movsd	%xmm0, -48(%rbp)
	movl	__BLNK__(%rip), %r12d
	movl	$1, 247260+__BLNK__(%rip)
.L323:
	movl	247260+__BLNK__(%rip), %eax
	cmpl	%eax, %r12d
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L344
	movl	4+__BLNK__(%rip), %r13d
	movl	$1, 263024+__BLNK__(%rip)
.L322:
	movl	263024+__BLNK__(%rip), %eax
	cmpl	%eax, %r13d
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L345
	movl	$1, 350496+__BLNK__(%rip)
.L321:
	movl	350496+__BLNK__(%rip), %eax
	cmpl	$3, %eax
	setg	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L346
	movl	350496+__BLNK__(%rip), %eax
	cmpl	$1, %eax
	jne	.L294
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$30007, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 350840+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$30107, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 350848+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$30207, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 350856+__BLNK__(%rip)
.L294:
	movl	350496+__BLNK__(%rip), %eax
	cmpl	$2, %eax
	jne	.L295
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43208, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 350840+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43408, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 350848+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43608, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 350856+__BLNK__(%rip)
.L295:
	movl	350496+__BLNK__(%rip), %eax
	cmpl	$3, %eax
	jne	.L296
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43308, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 350840+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43508, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 350848+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43708, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 350856+__BLNK__(%rip)
.L296:
	movl	351132+__BLNK__(%rip), %eax
	cmpl	$1, %eax
	jne	.L297
	movl	350960+__BLNK__(%rip), %eax
	cmpl	$1, %eax
	jne	.L297
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43813, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	350840+__BLNK__(%rip), %xmm1
	comisd	%xmm1, %xmm0
	jb	.L297
	call	perple_
.L297:
	movl	350960+__BLNK__(%rip), %eax
	cmpl	$1, %eax
	setne	%al
	movzbl	%al, %edx
	movl	351132+__BLNK__(%rip), %eax
	cmpl	$1, %eax
	setne	%al
	movzbl	%al, %eax
	orl	%edx, %eax
	testl	%eax, %eax
	je	.L299
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43813, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	350840+__BLNK__(%rip), %xmm1
	comisd	%xmm1, %xmm0
	jb	.L299
	movsd	350840+__BLNK__(%rip), %xmm0
	comisd	-40(%rbp), %xmm0
	jb	.L299
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43823, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm5
	movsd	%xmm5, -632(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43813, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	350840+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -640(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43860, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	mulsd	-640(%rbp), %xmm0
	addsd	-632(%rbp), %xmm0
	movsd	%xmm0, -64(%rbp)
	movsd	350848+__BLNK__(%rip), %xmm0
	comisd	-64(%rbp), %xmm0
	jb	.L299
	call	perple_
.L299:
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43813, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movsd	350840+__BLNK__(%rip), %xmm0
	comisd	%xmm1, %xmm0
	jb	.L303
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43833, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	350840+__BLNK__(%rip), %xmm1
	comisd	%xmm1, %xmm0
	jb	.L303
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43823, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm5
	movsd	%xmm5, -632(%rbp)
	movsd	350840+__BLNK__(%rip), %xmm0
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43813, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -640(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43860, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	-640(%rbp), %xmm1
	divsd	%xmm0, %xmm1
	movsd	-632(%rbp), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, -64(%rbp)
	movsd	350848+__BLNK__(%rip), %xmm0
	comisd	-64(%rbp), %xmm0
	jb	.L303
	call	perple_
.L303:
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43833, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movsd	350840+__BLNK__(%rip), %xmm0
	comisd	%xmm1, %xmm0
	jb	.L307
	movl	-52(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$87772, %rax
	leaq	0(,%rax,4), %rdx
	leaq	__BLNK__(%rip), %rax
	movl	(%rdx,%rax), %edx
	movl	351216+__BLNK__(%rip), %eax
	cmpl	%eax, %edx
	jne	.L309
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43813, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm2
	movsd	%xmm2, -632(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43843, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43823, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -640(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43860, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	mulsd	-640(%rbp), %xmm0
	addsd	-632(%rbp), %xmm0
	movsd	%xmm0, -88(%rbp)
	movsd	350840+__BLNK__(%rip), %xmm1
	movsd	-88(%rbp), %xmm0
	comisd	%xmm1, %xmm0
	jb	.L307
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43843, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm6
	movsd	%xmm6, -632(%rbp)
	movsd	350840+__BLNK__(%rip), %xmm0
	subsd	-88(%rbp), %xmm0
	movsd	%xmm0, -640(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43860, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	-640(%rbp), %xmm1
	divsd	%xmm0, %xmm1
	movsd	-632(%rbp), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, -64(%rbp)
	movsd	350848+__BLNK__(%rip), %xmm0
	comisd	-64(%rbp), %xmm0
	jb	.L307
	call	perple_
	jmp	.L307
.L309:
	movsd	350840+__BLNK__(%rip), %xmm1
	movsd	350864+__BLNK__(%rip), %xmm0
	comisd	%xmm1, %xmm0
	jb	.L307
	movsd	-40(%rbp), %xmm0
	movsd	%xmm0, -72(%rbp)
	movsd	-48(%rbp), %xmm0
	movsd	%xmm0, -80(%rbp)
	movl	-56(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$43823, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	-56(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$43843, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -632(%rbp)
	movl	-56(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$43813, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm4
	movsd	%xmm4, -640(%rbp)
	movl	-56(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$43860, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	mulsd	-640(%rbp), %xmm0
	addsd	-632(%rbp), %xmm0
	movsd	%xmm0, -40(%rbp)
	movl	-56(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$43833, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm6
	movsd	%xmm6, -632(%rbp)
	movl	-56(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$43892, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	mulsd	-632(%rbp), %xmm0
	movsd	-40(%rbp), %xmm1
	addsd	%xmm1, %xmm0
	movsd	%xmm0, -40(%rbp)
	movl	-56(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$43860, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	%xmm0, -632(%rbp)
	movl	-56(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$43892, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	addsd	-632(%rbp), %xmm0
	movapd	%xmm0, %xmm1
	movsd	-40(%rbp), %xmm0
	divsd	%xmm1, %xmm0
	movsd	%xmm0, -40(%rbp)
	movl	-56(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$43823, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm3
	movsd	%xmm3, -632(%rbp)
	movl	-56(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$43813, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	subsd	-40(%rbp), %xmm0
	movsd	%xmm0, -640(%rbp)
	movl	-56(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$43860, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	mulsd	-640(%rbp), %xmm0
	addsd	-632(%rbp), %xmm0
	movsd	%xmm0, -48(%rbp)
	movsd	350840+__BLNK__(%rip), %xmm0
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43813, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -632(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43860, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	-632(%rbp), %xmm1
	divsd	%xmm0, %xmm1
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43823, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, -64(%rbp)
	movsd	350848+__BLNK__(%rip), %xmm0
	comisd	-64(%rbp), %xmm0
	jbe	.L313
	movsd	350840+__BLNK__(%rip), %xmm1
	movsd	-40(%rbp), %xmm0
	comisd	%xmm1, %xmm0
	jb	.L340
	call	perple_
	jmp	.L313
.L340:
	movsd	350840+__BLNK__(%rip), %xmm0
	subsd	-40(%rbp), %xmm0
	movsd	%xmm0, -632(%rbp)
	movl	-56(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$43860, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	-632(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movsd	-48(%rbp), %xmm0
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -64(%rbp)
	movsd	350848+__BLNK__(%rip), %xmm1
	movsd	-64(%rbp), %xmm0
	comisd	%xmm1, %xmm0
	jb	.L313
	call	perple_
.L313:
	movsd	-72(%rbp), %xmm0
	movsd	%xmm0, -40(%rbp)
	movsd	-80(%rbp), %xmm0
	movsd	%xmm0, -48(%rbp)
.L307:
	movl	350496+__BLNK__(%rip), %eax
	cmpl	$1, %eax
	jne	.L318
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	movsd	350856+__BLNK__(%rip), %xmm0
	addq	$30207, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
.L318:
	movl	350496+__BLNK__(%rip), %eax
	cmpl	$2, %eax
	jne	.L319
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	movsd	350856+__BLNK__(%rip), %xmm0
	addq	$43608, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
.L319:
	movl	350496+__BLNK__(%rip), %eax
	cmpl	$3, %eax
	jne	.L320
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	movsd	350856+__BLNK__(%rip), %xmm0
	addq	$43708, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
.L320:
	movl	350496+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 350496+__BLNK__(%rip)
	jmp	.L321
.L346:
	nop
	movl	263024+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 263024+__BLNK__(%rip)
	jmp	.L322
.L345:
	nop
	movl	247260+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 247260+__BLNK__(%rip)
	jmp	.L323
.L344:
	nop
	addl	$1, -52(%rbp)
	jmp	.L324
.L343:
	nop
	nop
.L342:
	nop
	addq	$616, %rsp
	popq	%rbx
	popq	%r12
	popq	%r13
	popq	%rbp
	.cfi_def_cfa 7, 8
	ret
	.cfi_endproc
.LFE17:
	.size	flaple_, .-flaple_
	.globl	perple_
	.type	perple_, @function
perple_:
.LFB18:
	.cfi_startproc
	pushq	%rbp
	.cfi_def_cfa_offset 16
	.cfi_offset 6, -16
	movq	%rsp, %rbp
	.cfi_def_cfa_register 6
	subq	$32, %rsp
	movsd	350848+__BLNK__(%rip), %xmm0
	movsd	350872+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -24(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43860, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	-24(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movsd	350864+__BLNK__(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, 350824+__BLNK__(%rip)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43860, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	350840+__BLNK__(%rip), %xmm1
	mulsd	%xmm1, %xmm0
	movsd	%xmm0, -24(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43860, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	-24(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movsd	350824+__BLNK__(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, 350824+__BLNK__(%rip)
	movsd	350824+__BLNK__(%rip), %xmm4
	movsd	%xmm4, -24(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43860, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	%xmm0, -32(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43860, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	-32(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movsd	.LC1(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movapd	%xmm0, %xmm1
	movsd	-24(%rbp), %xmm0
	divsd	%xmm1, %xmm0
	movsd	%xmm0, 350824+__BLNK__(%rip)
	movsd	350840+__BLNK__(%rip), %xmm0
	movsd	350824+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -24(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43860, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	-24(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movsd	350848+__BLNK__(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, 350832+__BLNK__(%rip)
	movsd	350840+__BLNK__(%rip), %xmm0
	movsd	350824+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movapd	%xmm0, %xmm1
	mulsd	%xmm0, %xmm1
	movsd	350848+__BLNK__(%rip), %xmm0
	movsd	350832+__BLNK__(%rip), %xmm2
	subsd	%xmm2, %xmm0
	mulsd	%xmm0, %xmm0
	addsd	%xmm1, %xmm0
	movq	%xmm0, %rax
	movsd	.LC4(%rip), %xmm0
	movapd	%xmm0, %xmm1
	movq	%rax, %xmm0
	call	pow@PLT
	movq	%xmm0, %rax
	movq	%rax, -8(%rbp)
	movsd	350856+__BLNK__(%rip), %xmm5
	movsd	%xmm5, -24(%rbp)
	movq	262192+__BLNK__(%rip), %rax
	movq	%rax, %xmm0
	call	cos@PLT
	movq	%xmm0, %rax
	movq	%rax, %xmm3
	mulsd	-8(%rbp), %xmm3
	movsd	%xmm3, -32(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43871, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	sin@PLT
	movsd	-32(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movsd	-24(%rbp), %xmm0
	subsd	%xmm1, %xmm0
	movsd	%xmm0, 350856+__BLNK__(%rip)
	movl	350496+__BLNK__(%rip), %eax
	cmpl	$1, %eax
	jne	.L350
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$44222, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm6
	movsd	%xmm6, -24(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43871, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	%xmm0, -32(%rbp)
	movl	350960+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43860, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	cos@PLT
	mulsd	-32(%rbp), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addsd	-24(%rbp), %xmm0
	addq	$44222, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	nop
.L350:
	nop
	leave
	.cfi_def_cfa 7, 8
	ret
	.cfi_endproc
.LFE18:
	.size	perple_, .-perple_
	.globl	slope_
	.type	slope_, @function
slope_:
.LFB19:
	.cfi_startproc
	pushq	%rbp
	.cfi_def_cfa_offset 16
	.cfi_offset 6, -16
	movq	%rsp, %rbp
	.cfi_def_cfa_register 6
	movl	__BLNK__(%rip), %ecx
	movl	$1, 247260+__BLNK__(%rip)
.L355:
	movl	247260+__BLNK__(%rip), %eax
	cmpl	%eax, %ecx
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L357
	movl	4+__BLNK__(%rip), %esi
	movl	$1, 263024+__BLNK__(%rip)
.L354:
	movl	263024+__BLNK__(%rip), %eax
	cmpl	%eax, %esi
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L358
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$44222, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	pxor	%xmm0, %xmm0
	movsd	%xmm0, (%rdx,%rax)
	movl	263024+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 263024+__BLNK__(%rip)
	jmp	.L354
.L358:
	nop
	movl	247260+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 247260+__BLNK__(%rip)
	jmp	.L355
.L357:
	nop
	nop
	popq	%rbp
	.cfi_def_cfa 7, 8
	ret
	.cfi_endproc
.LFE19:
	.size	slope_, .-slope_
	.globl	zwingin_
	.type	zwingin_, @function
zwingin_:
.LFB20:
	.cfi_startproc
	pushq	%rbp
	.cfi_def_cfa_offset 16
	.cfi_offset 6, -16
	movq	%rsp, %rbp
	.cfi_def_cfa_register 6
	movl	257376+__BLNK__(%rip), %eax
	cmpl	$10, %eax
	jne	.L394
	movl	__BLNK__(%rip), %edx
	movl	$1, 247260+__BLNK__(%rip)
.L362:
	movl	247260+__BLNK__(%rip), %eax
	cmpl	%eax, %edx
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L395
	movl	247260+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 247260+__BLNK__(%rip)
	jmp	.L362
.L395:
	nop
	movl	__BLNK__(%rip), %edx
	movl	$1, 247260+__BLNK__(%rip)
.L364:
	movl	247260+__BLNK__(%rip), %eax
	cmpl	%eax, %edx
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L396
	movl	247260+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 247260+__BLNK__(%rip)
	jmp	.L364
.L396:
	nop
	movl	__BLNK__(%rip), %ecx
	movl	$1, 247260+__BLNK__(%rip)
.L366:
	movl	247260+__BLNK__(%rip), %eax
	cmpl	%eax, %ecx
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L397
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$30930, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	pxor	%xmm0, %xmm0
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 247260+__BLNK__(%rip)
	jmp	.L366
.L397:
	nop
	movl	__BLNK__(%rip), %ecx
	movl	$1, 247260+__BLNK__(%rip)
.L368:
	movl	247260+__BLNK__(%rip), %eax
	cmpl	%eax, %ecx
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L398
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$30960, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	pxor	%xmm0, %xmm0
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 247260+__BLNK__(%rip)
	jmp	.L368
.L398:
	nop
	movl	__BLNK__(%rip), %edx
	movl	$1, 247260+__BLNK__(%rip)
.L372:
	movl	247260+__BLNK__(%rip), %eax
	cmpl	%eax, %edx
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L399
	movl	4+__BLNK__(%rip), %ecx
	movl	$1, 263024+__BLNK__(%rip)
.L371:
	movl	263024+__BLNK__(%rip), %eax
	cmpl	%eax, %ecx
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L400
	movl	263024+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 263024+__BLNK__(%rip)
	jmp	.L371
.L400:
	nop
	movl	247260+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 247260+__BLNK__(%rip)
	jmp	.L372
.L399:
	nop
	movl	__BLNK__(%rip), %edx
	movl	$1, 247260+__BLNK__(%rip)
.L376:
	movl	247260+__BLNK__(%rip), %eax
	cmpl	%eax, %edx
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L401
	movl	4+__BLNK__(%rip), %ecx
	movl	$1, 263024+__BLNK__(%rip)
.L375:
	movl	263024+__BLNK__(%rip), %eax
	cmpl	%eax, %ecx
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L402
	movl	263024+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 263024+__BLNK__(%rip)
	jmp	.L375
.L402:
	nop
	movl	247260+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 247260+__BLNK__(%rip)
	jmp	.L376
.L401:
	nop
	movl	__BLNK__(%rip), %edx
	movl	$1, 247260+__BLNK__(%rip)
.L380:
	movl	247260+__BLNK__(%rip), %eax
	cmpl	%eax, %edx
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L403
	movl	4+__BLNK__(%rip), %ecx
	movl	$1, 263024+__BLNK__(%rip)
.L379:
	movl	263024+__BLNK__(%rip), %eax
	cmpl	%eax, %ecx
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L404
	movl	263024+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 263024+__BLNK__(%rip)
	jmp	.L379
.L404:
	nop
	movl	247260+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 247260+__BLNK__(%rip)
	jmp	.L380
.L403:
	nop
	movl	__BLNK__(%rip), %ecx
	movl	$1, 247260+__BLNK__(%rip)
.L384:
	movl	247260+__BLNK__(%rip), %eax
	cmpl	%eax, %ecx
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L405
	movl	4+__BLNK__(%rip), %esi
	movl	$1, 263024+__BLNK__(%rip)
.L383:
	movl	263024+__BLNK__(%rip), %eax
	cmpl	%eax, %esi
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L406
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43608, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	pxor	%xmm0, %xmm0
	movsd	%xmm0, (%rdx,%rax)
	movl	263024+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 263024+__BLNK__(%rip)
	jmp	.L383
.L406:
	nop
	movl	247260+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 247260+__BLNK__(%rip)
	jmp	.L384
.L405:
	nop
	movl	__BLNK__(%rip), %ecx
	movl	$1, 247260+__BLNK__(%rip)
.L388:
	movl	247260+__BLNK__(%rip), %eax
	cmpl	%eax, %ecx
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L407
	movl	4+__BLNK__(%rip), %esi
	movl	$1, 263024+__BLNK__(%rip)
.L387:
	movl	263024+__BLNK__(%rip), %eax
	cmpl	%eax, %esi
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L408
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43708, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	pxor	%xmm0, %xmm0
	movsd	%xmm0, (%rdx,%rax)
	movl	263024+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 263024+__BLNK__(%rip)
	jmp	.L387
.L408:
	nop
	movl	247260+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 247260+__BLNK__(%rip)
	jmp	.L388
.L407:
	nop
	movl	__BLNK__(%rip), %ecx
	movl	$1, 247260+__BLNK__(%rip)
.L392:
	movl	247260+__BLNK__(%rip), %eax
	cmpl	%eax, %ecx
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L409
	movl	4+__BLNK__(%rip), %esi
	movl	$1, 263024+__BLNK__(%rip)
.L391:
	movl	263024+__BLNK__(%rip), %eax
	cmpl	%eax, %esi
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L410
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$30207, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	pxor	%xmm0, %xmm0
	movsd	%xmm0, (%rdx,%rax)
	movl	263024+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 263024+__BLNK__(%rip)
	jmp	.L391
.L410:
	nop
	movl	247260+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 247260+__BLNK__(%rip)
	jmp	.L392
.L409:
	nop
	nop
.L394:
	nop
	popq	%rbp
	.cfi_def_cfa 7, 8
	ret
	.cfi_endproc
.LFE20:
	.size	zwingin_, .-zwingin_
	.section	.rodata
.LC41:
	.ascii	"AREA OF WING"
	.text
	.globl	geom_
	.type	geom_, @function
geom_:
.LFB21:
	.cfi_startproc
	pushq	%rbp
	.cfi_def_cfa_offset 16
	.cfi_offset 6, -16
	movq	%rsp, %rbp
	.cfi_def_cfa_register 6
	pushq	%r12
	pushq	%rbx
	subq	$816, %rsp
	.cfi_offset 12, -24
	.cfi_offset 3, -32
	movl	$0, 352112+__BLNK__(%rip)
	movl	352192+__BLNK__(%rip), %eax
	cmpl	$1, %eax
	jle	.L412
	movl	352192+__BLNK__(%rip), %eax
	subl	$1, %eax
	movl	%eax, 352112+__BLNK__(%rip)
	movl	352112+__BLNK__(%rip), %ebx
	movl	$1, 247260+__BLNK__(%rip)
.L414:
	movl	247260+__BLNK__(%rip), %eax
	cmpl	%eax, %ebx
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L446
	movl	247260+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, -100(%rbp)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$44015, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	mulsd	%xmm0, %xmm0
	movsd	%xmm0, -832(%rbp)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$44044, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	.LC1(%rip), %xmm1
	divsd	%xmm0, %xmm1
	movsd	%xmm1, -824(%rbp)
	movl	-100(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$44044, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	.LC1(%rip), %xmm1
	divsd	%xmm0, %xmm1
	movsd	-824(%rbp), %xmm0
	subsd	%xmm1, %xmm0
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	mulsd	-832(%rbp), %xmm0
	movsd	%xmm0, -272(%rbp,%rax,8)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$32880, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm4
	movsd	%xmm4, -824(%rbp)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$44044, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	.LC1(%rip), %xmm1
	divsd	%xmm0, %xmm1
	movsd	%xmm1, -832(%rbp)
	movl	-100(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$44044, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	.LC1(%rip), %xmm1
	divsd	%xmm0, %xmm1
	movsd	-832(%rbp), %xmm0
	subsd	%xmm1, %xmm0
	movapd	%xmm0, %xmm1
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$44015, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	mulsd	%xmm0, %xmm1
	movl	-100(%rbp), %eax
	cltq
	subq	$1, %rax
	movsd	-824(%rbp), %xmm0
	subsd	%xmm1, %xmm0
	addq	$32880, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 247260+__BLNK__(%rip)
	jmp	.L414
.L446:
	nop
.L412:
	movl	352192+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$32880, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movsd	263120+__BLNK__(%rip), %xmm0
	addsd	%xmm1, %xmm0
	addsd	%xmm0, %xmm0
	movsd	%xmm0, -824(%rbp)
	movl	352192+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$44044, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	mulsd	-824(%rbp), %xmm0
	movsd	%xmm0, -112(%rbp)
	movl	352192+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$44044, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	263128+__BLNK__(%rip), %xmm1
	mulsd	%xmm1, %xmm0
	movsd	%xmm0, -120(%rbp)
	movsd	-112(%rbp), %xmm0
	movsd	.LC9(%rip), %xmm1
	divsd	%xmm1, %xmm0
	subsd	-120(%rbp), %xmm0
	addsd	%xmm0, %xmm0
	movsd	%xmm0, 345656+__BLNK__(%rip)
	movsd	263128+__BLNK__(%rip), %xmm1
	movsd	.LC4(%rip), %xmm0
	mulsd	%xmm1, %xmm0
	movsd	-120(%rbp), %xmm1
	mulsd	%xmm1, %xmm0
	movsd	%xmm0, -128(%rbp)
	movsd	263120+__BLNK__(%rip), %xmm1
	movsd	.LC4(%rip), %xmm0
	mulsd	%xmm0, %xmm1
	movsd	345656+__BLNK__(%rip), %xmm0
	movsd	.LC9(%rip), %xmm2
	divsd	%xmm2, %xmm0
	mulsd	%xmm1, %xmm0
	movsd	%xmm0, -24(%rbp)
	movl	352192+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$32880, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movsd	263120+__BLNK__(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movapd	%xmm0, %xmm1
	movsd	.LC4(%rip), %xmm0
	mulsd	%xmm0, %xmm1
	movsd	-112(%rbp), %xmm0
	movsd	.LC9(%rip), %xmm2
	divsd	%xmm2, %xmm0
	mulsd	%xmm1, %xmm0
	movsd	%xmm0, -136(%rbp)
	movl	352192+__BLNK__(%rip), %eax
	cmpl	$1, %eax
	jne	.L415
	movsd	345656+__BLNK__(%rip), %xmm0
	movsd	.LC9(%rip), %xmm1
	divsd	%xmm1, %xmm0
	movsd	%xmm0, 352120+__BLNK__(%rip)
.L415:
	movl	352196+__BLNK__(%rip), %eax
	cmpl	$1, %eax
	jne	.L416
	movsd	345656+__BLNK__(%rip), %xmm0
	movsd	.LC9(%rip), %xmm1
	divsd	%xmm1, %xmm0
	movsd	%xmm0, 352280+__BLNK__(%rip)
	movsd	345656+__BLNK__(%rip), %xmm0
	movsd	.LC9(%rip), %xmm1
	divsd	%xmm1, %xmm0
	movsd	%xmm0, 353336+__BLNK__(%rip)
.L416:
	movsd	345560+__BLNK__(%rip), %xmm1
	movsd	345656+__BLNK__(%rip), %xmm0
	mulsd	%xmm1, %xmm0
	movsd	%xmm0, 345560+__BLNK__(%rip)
	movsd	345560+__BLNK__(%rip), %xmm6
	movsd	%xmm6, -824(%rbp)
	movq	345544+__BLNK__(%rip), %rax
	movq	%rax, %xmm0
	call	sin@PLT
	movapd	%xmm0, %xmm1
	movsd	-824(%rbp), %xmm0
	divsd	%xmm1, %xmm0
	movsd	%xmm0, 353760+__BLNK__(%rip)
	movsd	353760+__BLNK__(%rip), %xmm1
	movsd	.LC1(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, 353768+__BLNK__(%rip)
	movl	$0, 353408+__BLNK__(%rip)
	pxor	%xmm0, %xmm0
	movsd	%xmm0, -40(%rbp)
	movl	352196+__BLNK__(%rip), %eax
	cmpl	$1, %eax
	jle	.L417
	movsd	-24(%rbp), %xmm0
	addsd	%xmm0, %xmm0
	movsd	%xmm0, -24(%rbp)
	movl	352196+__BLNK__(%rip), %eax
	subl	$1, %eax
	movl	%eax, 353408+__BLNK__(%rip)
	movl	353408+__BLNK__(%rip), %ebx
	movl	$1, 247260+__BLNK__(%rip)
.L425:
	movl	247260+__BLNK__(%rip), %eax
	cmpl	%eax, %ebx
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L447
	movl	247260+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, -100(%rbp)
	movl	247260+__BLNK__(%rip), %eax
	subl	$1, %eax
	movl	%eax, -140(%rbp)
	movl	247260+__BLNK__(%rip), %eax
	cmpl	$1, %eax
	jne	.L419
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$44035, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	263040+__BLNK__(%rip), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -48(%rbp)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$44025, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movsd	.LC40(%rip), %xmm0
	comisd	%xmm1, %xmm0
	jbe	.L445
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	movsd	352016+__BLNK__(%rip), %xmm0
	addq	$44167, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	jmp	.L422
.L445:
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$44025, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movapd	%xmm0, %xmm1
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	movsd	-48(%rbp), %xmm0
	divsd	%xmm1, %xmm0
	addq	$44167, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	jmp	.L422
.L419:
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$44035, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	-140(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$44035, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -48(%rbp)
	movl	-140(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$44167, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm7
	movsd	%xmm7, -824(%rbp)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$44025, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	-48(%rbp), %xmm1
	divsd	%xmm0, %xmm1
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	movsd	-824(%rbp), %xmm0
	addsd	%xmm1, %xmm0
	addq	$44167, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
.L422:
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$44025, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	comisd	.LC40(%rip), %xmm0
	jbe	.L423
	movsd	-48(%rbp), %xmm0
	mulsd	%xmm0, %xmm0
	movsd	%xmm0, -832(%rbp)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$44025, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	.LC4(%rip), %xmm1
	divsd	%xmm0, %xmm1
	movsd	%xmm1, -824(%rbp)
	movl	-100(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$44025, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	.LC4(%rip), %xmm1
	divsd	%xmm0, %xmm1
	movsd	-824(%rbp), %xmm0
	subsd	%xmm1, %xmm0
	mulsd	-832(%rbp), %xmm0
	movsd	%xmm0, -40(%rbp)
.L423:
	movsd	-24(%rbp), %xmm0
	subsd	-40(%rbp), %xmm0
	movsd	%xmm0, -24(%rbp)
	movl	247260+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 247260+__BLNK__(%rip)
	jmp	.L425
.L447:
	nop
	movsd	263120+__BLNK__(%rip), %xmm1
	movsd	.LC4(%rip), %xmm0
	mulsd	%xmm0, %xmm1
	movsd	263120+__BLNK__(%rip), %xmm0
	mulsd	%xmm0, %xmm1
	movsd	%xmm1, -824(%rbp)
	movl	352196+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$44025, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movapd	%xmm0, %xmm1
	movsd	-824(%rbp), %xmm0
	divsd	%xmm1, %xmm0
	movsd	%xmm0, -152(%rbp)
	movsd	-24(%rbp), %xmm0
	subsd	-152(%rbp), %xmm0
	movsd	%xmm0, -24(%rbp)
.L417:
	movsd	-136(%rbp), %xmm0
	subsd	-24(%rbp), %xmm0
	subsd	-128(%rbp), %xmm0
	addsd	%xmm0, %xmm0
	movsd	%xmm0, 353696+__BLNK__(%rip)
	leaq	.LC7(%rip), %rax
	movq	%rax, -808(%rbp)
	movl	$133, -800(%rbp)
	movl	$128, -816(%rbp)
	movl	$6, -812(%rbp)
	leaq	-816(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write@PLT
	leaq	-816(%rbp), %rax
	movl	$12, %edx
	leaq	.LC41(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_character_write@PLT
	leaq	-816(%rbp), %rax
	movl	$8, %edx
	leaq	353696+__BLNK__(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_real_write@PLT
	leaq	-816(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write_done@PLT
	movl	352192+__BLNK__(%rip), %eax
	cmpl	$1, %eax
	jle	.L426
	movl	352112+__BLNK__(%rip), %edx
	movl	$1, 247260+__BLNK__(%rip)
.L428:
	movl	247260+__BLNK__(%rip), %eax
	cmpl	%eax, %edx
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L448
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	movsd	-272(%rbp,%rax,8), %xmm1
	movsd	353696+__BLNK__(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, 353696+__BLNK__(%rip)
	movl	247260+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 247260+__BLNK__(%rip)
	jmp	.L428
.L448:
	nop
.L426:
	movsd	345656+__BLNK__(%rip), %xmm1
	movsd	345656+__BLNK__(%rip), %xmm0
	mulsd	%xmm1, %xmm0
	movsd	353696+__BLNK__(%rip), %xmm1
	divsd	%xmm1, %xmm0
	movsd	%xmm0, -280(%rbp)
	leaq	.LC7(%rip), %rax
	movq	%rax, -808(%rbp)
	movl	$140, -800(%rbp)
	movl	$128, -816(%rbp)
	movl	$6, -812(%rbp)
	leaq	-816(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write@PLT
	leaq	-816(%rbp), %rax
	movl	$12, %edx
	leaq	.LC22(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_character_write@PLT
	leaq	-280(%rbp), %rcx
	leaq	-816(%rbp), %rax
	movl	$8, %edx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_real_write@PLT
	leaq	-816(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write_done@PLT
	movsd	345656+__BLNK__(%rip), %xmm1
	movl	__BLNK__(%rip), %eax
	pxor	%xmm0, %xmm0
	cvtsi2ssl	%eax, %xmm0
	addss	%xmm0, %xmm0
	pxor	%xmm2, %xmm2
	cvtss2sd	%xmm0, %xmm2
	divsd	%xmm2, %xmm1
	movapd	%xmm1, %xmm0
	movsd	%xmm0, 262208+__BLNK__(%rip)
	movsd	262208+__BLNK__(%rip), %xmm1
	movsd	.LC42(%rip), %xmm0
	mulsd	%xmm1, %xmm0
	movsd	353696+__BLNK__(%rip), %xmm1
	divsd	%xmm1, %xmm0
	movsd	%xmm0, 345568+__BLNK__(%rip)
	movl	__BLNK__(%rip), %ebx
	movl	$1, 247260+__BLNK__(%rip)
.L441:
	movl	247260+__BLNK__(%rip), %eax
	cmpl	%eax, %ebx
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L449
	movl	4+__BLNK__(%rip), %r12d
	movl	$1, 263024+__BLNK__(%rip)
.L440:
	movl	263024+__BLNK__(%rip), %eax
	cmpl	%eax, %r12d
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L450
	movl	247260+__BLNK__(%rip), %eax
	subl	$1, %eax
	movl	%eax, -140(%rbp)
	movl	263024+__BLNK__(%rip), %eax
	subl	$1, %eax
	movl	%eax, -156(%rbp)
	movl	247260+__BLNK__(%rip), %eax
	cmpl	$1, %eax
	jne	.L431
	movsd	262208+__BLNK__(%rip), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	movsd	.LC9(%rip), %xmm1
	divsd	%xmm1, %xmm0
	addq	$30107, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$30107, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	262208+__BLNK__(%rip), %xmm1
	movsd	.LC9(%rip), %xmm2
	divsd	%xmm2, %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	subsd	%xmm1, %xmm0
	addq	$43408, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$30107, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movsd	262208+__BLNK__(%rip), %xmm0
	movsd	.LC9(%rip), %xmm2
	divsd	%xmm2, %xmm0
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addsd	%xmm1, %xmm0
	addq	$43508, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	jmp	.L432
.L431:
	movl	-140(%rbp), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$30107, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movsd	262208+__BLNK__(%rip), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addsd	%xmm1, %xmm0
	addq	$30107, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$30107, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	262208+__BLNK__(%rip), %xmm1
	movsd	.LC9(%rip), %xmm2
	divsd	%xmm2, %xmm1
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	subsd	%xmm1, %xmm0
	addq	$43408, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$30107, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movsd	262208+__BLNK__(%rip), %xmm0
	movsd	.LC9(%rip), %xmm2
	divsd	%xmm2, %xmm0
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addsd	%xmm1, %xmm0
	addq	$43508, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
.L432:
	movl	$1, -28(%rbp)
.L437:
	cmpl	$3, -28(%rbp)
	setg	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L451
	cmpl	$1, -28(%rbp)
	jne	.L434
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$30107, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, 353320+__BLNK__(%rip)
	call	found_
	movsd	353328+__BLNK__(%rip), %xmm0
	movsd	%xmm0, -80(%rbp)
	call	tefind_
	movsd	353416+__BLNK__(%rip), %xmm0
	movsd	%xmm0, -56(%rbp)
.L434:
	cmpl	$2, -28(%rbp)
	jne	.L435
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$30107, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	262208+__BLNK__(%rip), %xmm1
	movsd	.LC9(%rip), %xmm2
	divsd	%xmm2, %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, 353320+__BLNK__(%rip)
	call	found_
	movsd	353328+__BLNK__(%rip), %xmm0
	movsd	%xmm0, -88(%rbp)
	call	tefind_
	movsd	353416+__BLNK__(%rip), %xmm0
	movsd	%xmm0, -64(%rbp)
.L435:
	cmpl	$3, -28(%rbp)
	jne	.L436
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$30107, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movsd	262208+__BLNK__(%rip), %xmm0
	movsd	.LC9(%rip), %xmm2
	divsd	%xmm2, %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, 353320+__BLNK__(%rip)
	call	found_
	movsd	353328+__BLNK__(%rip), %xmm0
	movsd	%xmm0, -96(%rbp)
	call	tefind_
	movsd	353416+__BLNK__(%rip), %xmm0
	movsd	%xmm0, -72(%rbp)
.L436:
	addl	$1, -28(%rbp)
	jmp	.L437
.L451:
	nop
	movsd	-56(%rbp), %xmm1
	movsd	.LC1(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	subsd	-80(%rbp), %xmm0
	addq	$43197, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movsd	-64(%rbp), %xmm1
	movsd	.LC1(%rip), %xmm0
	addsd	%xmm1, %xmm0
	subsd	-88(%rbp), %xmm0
	movsd	%xmm0, -168(%rbp)
	movsd	-72(%rbp), %xmm1
	movsd	.LC1(%rip), %xmm0
	addsd	%xmm1, %xmm0
	subsd	-96(%rbp), %xmm0
	movsd	%xmm0, -176(%rbp)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$43197, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	4+__BLNK__(%rip), %eax
	pxor	%xmm1, %xmm1
	cvtsi2ssl	%eax, %xmm1
	cvtss2sd	%xmm1, %xmm1
	divsd	%xmm1, %xmm0
	movsd	%xmm0, -184(%rbp)
	movl	4+__BLNK__(%rip), %eax
	pxor	%xmm0, %xmm0
	cvtsi2ssl	%eax, %xmm0
	pxor	%xmm1, %xmm1
	cvtss2sd	%xmm0, %xmm1
	movsd	-168(%rbp), %xmm0
	divsd	%xmm1, %xmm0
	movsd	%xmm0, -192(%rbp)
	movl	4+__BLNK__(%rip), %eax
	pxor	%xmm0, %xmm0
	cvtsi2ssl	%eax, %xmm0
	pxor	%xmm1, %xmm1
	cvtss2sd	%xmm0, %xmm1
	movsd	-176(%rbp), %xmm0
	divsd	%xmm1, %xmm0
	movsd	%xmm0, -200(%rbp)
	movl	263024+__BLNK__(%rip), %eax
	cmpl	$1, %eax
	jne	.L438
	movsd	-184(%rbp), %xmm1
	movsd	.LC43(%rip), %xmm0
	mulsd	%xmm0, %xmm1
	movsd	-80(%rbp), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addsd	%xmm1, %xmm0
	addq	$30007, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movsd	-192(%rbp), %xmm1
	movsd	.LC13(%rip), %xmm0
	mulsd	%xmm0, %xmm1
	movsd	-88(%rbp), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addsd	%xmm1, %xmm0
	addq	$43208, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movsd	-200(%rbp), %xmm1
	movsd	.LC13(%rip), %xmm0
	mulsd	%xmm0, %xmm1
	movsd	-96(%rbp), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addsd	%xmm1, %xmm0
	addq	$43308, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	jmp	.L439
.L438:
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-156(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$30007, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addsd	-184(%rbp), %xmm0
	addq	$30007, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-156(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43208, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addsd	-192(%rbp), %xmm0
	addq	$43208, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	-156(%rbp), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addq	$43308, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	subq	$11, %rax
	addsd	-200(%rbp), %xmm0
	addq	$43308, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
.L439:
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	leaq	-11(%rax), %rdx
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rcx
	leaq	43408(%rdx), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	leaq	30920(%rcx), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	movslq	%eax, %rdx
	movq	%rdx, %rax
	salq	$2, %rax
	addq	%rdx, %rax
	addq	%rax, %rax
	movq	%rax, %rdx
	movl	263024+__BLNK__(%rip), %eax
	cltq
	addq	%rdx, %rax
	leaq	-11(%rax), %rdx
	movl	247260+__BLNK__(%rip), %eax
	cltq
	leaq	-1(%rax), %rcx
	leaq	43508(%rdx), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	leaq	30950(%rcx), %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	movsd	-168(%rbp), %xmm0
	addsd	-88(%rbp), %xmm0
	addq	$30910, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	movsd	-176(%rbp), %xmm0
	addsd	-96(%rbp), %xmm0
	addq	$30940, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	263024+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 263024+__BLNK__(%rip)
	jmp	.L440
.L450:
	nop
	movl	247260+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 247260+__BLNK__(%rip)
	jmp	.L441
.L449:
	nop
	nop
	addq	$816, %rsp
	popq	%rbx
	popq	%r12
	popq	%rbp
	.cfi_def_cfa 7, 8
	ret
	.cfi_endproc
.LFE21:
	.size	geom_, .-geom_
	.globl	tefind_
	.type	tefind_, @function
tefind_:
.LFB22:
	.cfi_startproc
	pushq	%rbp
	.cfi_def_cfa_offset 16
	.cfi_offset 6, -16
	movq	%rsp, %rbp
	.cfi_def_cfa_register 6
	pushq	%rbx
	subq	$56, %rsp
	.cfi_offset 3, -24
	movsd	353336+__BLNK__(%rip), %xmm0
	movsd	353320+__BLNK__(%rip), %xmm1
	comisd	%xmm1, %xmm0
	jb	.L471
	movq	352200+__BLNK__(%rip), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	353320+__BLNK__(%rip), %xmm1
	mulsd	%xmm1, %xmm0
	movsd	%xmm0, 353416+__BLNK__(%rip)
	jmp	.L452
.L471:
	movsd	.LC1(%rip), %xmm0
	movsd	%xmm0, -24(%rbp)
	movl	$1, -32(%rbp)
.L466:
	movsd	.LC36(%rip), %xmm0
	comisd	-24(%rbp), %xmm0
	seta	%al
	movzbl	%al, %eax
	xorl	$1, %eax
	testl	%eax, %eax
	jne	.L473
	addl	$1, -32(%rbp)
	movl	-32(%rbp), %eax
	subl	$1, %eax
	movl	%eax, -44(%rbp)
	movl	353408+__BLNK__(%rip), %eax
	cmpl	%eax, -32(%rbp)
	jg	.L457
	movl	-32(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$44167, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movsd	%xmm0, -40(%rbp)
	jmp	.L458
.L457:
	movsd	345656+__BLNK__(%rip), %xmm0
	movsd	%xmm0, -40(%rbp)
.L458:
	movsd	353320+__BLNK__(%rip), %xmm1
	movsd	-40(%rbp), %xmm0
	comisd	%xmm1, %xmm0
	jb	.L459
	movl	-44(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$44167, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	movsd	353320+__BLNK__(%rip), %xmm0
	comisd	%xmm1, %xmm0
	jbe	.L459
	movsd	.LC37(%rip), %xmm0
	movsd	%xmm0, -24(%rbp)
	movl	-44(%rbp), %ebx
	movl	$1, -28(%rbp)
.L465:
	cmpl	%ebx, -28(%rbp)
	setg	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L474
	movl	-28(%rbp), %eax
	subl	$1, %eax
	movl	%eax, -48(%rbp)
	cmpl	$1, -28(%rbp)
	jne	.L463
	movsd	353336+__BLNK__(%rip), %xmm2
	movsd	%xmm2, -56(%rbp)
	movq	352200+__BLNK__(%rip), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	mulsd	-56(%rbp), %xmm0
	movsd	%xmm0, 353416+__BLNK__(%rip)
	jmp	.L464
.L463:
	movl	-28(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$44167, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm0
	movl	-48(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$44167, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -56(%rbp)
	movl	-28(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$44025, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	-56(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movsd	353416+__BLNK__(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, 353416+__BLNK__(%rip)
.L464:
	addl	$1, -28(%rbp)
	jmp	.L465
.L474:
	nop
	movsd	353320+__BLNK__(%rip), %xmm0
	movl	-44(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$44167, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	subsd	%xmm1, %xmm0
	movsd	%xmm0, -56(%rbp)
	movl	-32(%rbp), %eax
	cltq
	subq	$1, %rax
	addq	$44025, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movq	(%rdx,%rax), %rax
	movq	%rax, %xmm0
	call	tan@PLT
	movsd	-56(%rbp), %xmm1
	mulsd	%xmm0, %xmm1
	movsd	353416+__BLNK__(%rip), %xmm0
	addsd	%xmm1, %xmm0
	movsd	%xmm0, 353416+__BLNK__(%rip)
.L459:
	jmp	.L466
.L473:
	nop
	nop
.L452:
	movq	-8(%rbp), %rbx
	leave
	.cfi_def_cfa 7, 8
	ret
	.cfi_endproc
.LFE22:
	.size	tefind_, .-tefind_
	.globl	vinitl_
	.type	vinitl_, @function
vinitl_:
.LFB23:
	.cfi_startproc
	pushq	%rbp
	.cfi_def_cfa_offset 16
	.cfi_offset 6, -16
	movq	%rsp, %rbp
	.cfi_def_cfa_register 6
	movsd	.LC44(%rip), %xmm0
	movsd	%xmm0, 257368+__BLNK__(%rip)
	movsd	.LC1(%rip), %xmm0
	movsd	%xmm0, 263032+__BLNK__(%rip)
	movl	4+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 262184+__BLNK__(%rip)
	movl	__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 257364+__BLNK__(%rip)
	movl	247268+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 262200+__BLNK__(%rip)
	movl	4+__BLNK__(%rip), %edx
	movl	262200+__BLNK__(%rip), %eax
	addl	%edx, %eax
	movl	%eax, 262216+__BLNK__(%rip)
	movl	4+__BLNK__(%rip), %edx
	movl	__BLNK__(%rip), %eax
	imull	%edx, %eax
	movl	%eax, 350464+__BLNK__(%rip)
	movl	__BLNK__(%rip), %edx
	movl	262200+__BLNK__(%rip), %eax
	imull	%edx, %eax
	movl	%eax, 350468+__BLNK__(%rip)
	movl	$1, 257380+__BLNK__(%rip)
	movl	$0, 350472+__BLNK__(%rip)
	movl	$0, 350476+__BLNK__(%rip)
	movl	$0, 257360+__BLNK__(%rip)
	movl	$1, 257376+__BLNK__(%rip)
	movl	$1, 350480+__BLNK__(%rip)
	movl	350464+__BLNK__(%rip), %eax
	movl	%eax, 350484+__BLNK__(%rip)
	movl	$100, 350488+__BLNK__(%rip)
	nop
	popq	%rbp
	.cfi_def_cfa 7, 8
	ret
	.cfi_endproc
.LFE23:
	.size	vinitl_, .-vinitl_
	.section	.rodata
.LC52:
	.ascii	"NCOUNT"
	.text
	.type	MAIN__, @function
MAIN__:
.LFB24:
	.cfi_startproc
	pushq	%rbp
	.cfi_def_cfa_offset 16
	.cfi_offset 6, -16
	movq	%rsp, %rbp
	.cfi_def_cfa_register 6
	pushq	%rbx
	subq	$1352, %rsp
	.cfi_offset 3, -24
	movl	$5, 4+__BLNK__(%rip)
	movl	$4, __BLNK__(%rip)
	movl	$10, 247268+__BLNK__(%rip)
	movsd	.LC45(%rip), %xmm0
	movsd	%xmm0, 247272+__BLNK__(%rip)
	call	vinitl_
	movsd	257368+__BLNK__(%rip), %xmm0
	movsd	.LC2(%rip), %xmm1
	divsd	%xmm1, %xmm0
	movapd	%xmm0, %xmm1
	movsd	.LC46(%rip), %xmm0
	mulsd	%xmm1, %xmm0
	movsd	%xmm0, 345544+__BLNK__(%rip)
	movl	$4, 345556+__BLNK__(%rip)
	movsd	.LC47(%rip), %xmm0
	movsd	%xmm0, 345560+__BLNK__(%rip)
	movsd	257368+__BLNK__(%rip), %xmm0
	movsd	.LC2(%rip), %xmm1
	divsd	%xmm1, %xmm0
	movapd	%xmm0, %xmm1
	movsd	.LC47(%rip), %xmm0
	mulsd	%xmm1, %xmm0
	movq	.LC10(%rip), %xmm1
	xorpd	%xmm1, %xmm0
	movsd	%xmm0, 262192+__BLNK__(%rip)
	movsd	.LC1(%rip), %xmm0
	movsd	%xmm0, 263040+__BLNK__(%rip)
	pxor	%xmm0, %xmm0
	movsd	%xmm0, 263128+__BLNK__(%rip)
	pxor	%xmm0, %xmm0
	movsd	%xmm0, 263120+__BLNK__(%rip)
	movsd	263040+__BLNK__(%rip), %xmm0
	movsd	%xmm0, 353744+__BLNK__(%rip)
	pxor	%xmm0, %xmm0
	movsd	%xmm0, 353752+__BLNK__(%rip)
	movl	$1, 352192+__BLNK__(%rip)
	movsd	257368+__BLNK__(%rip), %xmm0
	movsd	.LC2(%rip), %xmm1
	divsd	%xmm1, %xmm0
	movapd	%xmm0, %xmm1
	movsd	.LC48(%rip), %xmm0
	mulsd	%xmm1, %xmm0
	movsd	%xmm0, 352352+__BLNK__(%rip)
	movl	$1, 352196+__BLNK__(%rip)
	movsd	257368+__BLNK__(%rip), %xmm0
	movsd	.LC2(%rip), %xmm1
	divsd	%xmm1, %xmm0
	movapd	%xmm0, %xmm1
	pxor	%xmm0, %xmm0
	mulsd	%xmm1, %xmm0
	movsd	%xmm0, 352200+__BLNK__(%rip)
	movsd	.LC45(%rip), %xmm0
	movsd	%xmm0, 352016+__BLNK__(%rip)
	movl	$0, 351128+__BLNK__(%rip)
	movl	$1, 351864+__BLNK__(%rip)
	movl	$1, 351784+__BLNK__(%rip)
	movl	$5, 351824+__BLNK__(%rip)
	pxor	%xmm0, %xmm0
	movsd	%xmm0, 351704+__BLNK__(%rip)
	pxor	%xmm0, %xmm0
	movsd	%xmm0, 351624+__BLNK__(%rip)
	movsd	.LC1(%rip), %xmm0
	movsd	%xmm0, 351464+__BLNK__(%rip)
	pxor	%xmm0, %xmm0
	movsd	%xmm0, 351544+__BLNK__(%rip)
	movsd	.LC49(%rip), %xmm0
	movsd	%xmm0, 351304+__BLNK__(%rip)
	movsd	.LC50(%rip), %xmm0
	movsd	%xmm0, 351384+__BLNK__(%rip)
	movl	$1, 351260+__BLNK__(%rip)
	movsd	257368+__BLNK__(%rip), %xmm0
	movsd	.LC2(%rip), %xmm1
	divsd	%xmm1, %xmm0
	movapd	%xmm0, %xmm1
	movsd	.LC51(%rip), %xmm0
	mulsd	%xmm1, %xmm0
	movsd	%xmm0, 351872+__BLNK__(%rip)
	movl	$1, 351216+__BLNK__(%rip)
	call	geom_
	call	zwingin_
	call	slope_
	call	flaple_
	call	flapte_
	call	zwakein_
.L485:
	movl	257380+__BLNK__(%rip), %eax
	testl	%eax, %eax
	je	.L487
	movl	257360+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 257360+__BLNK__(%rip)
	leaq	.LC7(%rip), %rax
	movq	%rax, -1336(%rbp)
	movl	$17, -1328(%rbp)
	movl	$128, -1344(%rbp)
	movl	$6, -1340(%rbp)
	leaq	-1344(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write@PLT
	leaq	-1344(%rbp), %rax
	movl	$6, %edx
	leaq	.LC52(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_character_write@PLT
	leaq	-1344(%rbp), %rax
	movl	$4, %edx
	leaq	257360+__BLNK__(%rip), %rcx
	movq	%rcx, %rsi
	movq	%rax, %rdi
	call	_gfortran_transfer_integer_write@PLT
	leaq	-1344(%rbp), %rax
	movq	%rax, %rdi
	call	_gfortran_st_write_done@PLT
	call	biotvec_
	call	zwakein_
	movl	257376+__BLNK__(%rip), %eax
	cmpl	$1, %eax
	jne	.L480
	call	cndns4_
	call	cndns2_
	movl	350464+__BLNK__(%rip), %ebx
	movl	$1, 247260+__BLNK__(%rip)
.L482:
	movl	247260+__BLNK__(%rip), %eax
	cmpl	%eax, %ebx
	setl	%al
	movzbl	%al, %eax
	testl	%eax, %eax
	jne	.L488
	movsd	345544+__BLNK__(%rip), %xmm0
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	addq	$42992, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	(%rdx,%rax), %xmm1
	subsd	%xmm1, %xmm0
	movq	%xmm0, %rax
	movq	%rax, %xmm0
	call	sin@PLT
	movsd	263032+__BLNK__(%rip), %xmm1
	mulsd	%xmm1, %xmm0
	movsd	%xmm0, -1352(%rbp)
	movq	262192+__BLNK__(%rip), %rax
	movq	%rax, %xmm0
	call	cos@PLT
	movl	247260+__BLNK__(%rip), %eax
	cltq
	subq	$1, %rax
	mulsd	-1352(%rbp), %xmm0
	addq	$42892, %rax
	leaq	0(,%rax,8), %rdx
	leaq	__BLNK__(%rip), %rax
	movsd	%xmm0, (%rdx,%rax)
	movl	247260+__BLNK__(%rip), %eax
	addl	$1, %eax
	movl	%eax, 247260+__BLNK__(%rip)
	jmp	.L482
.L488:
	nop
	leaq	350472+__BLNK__(%rip), %rax
	pushq	%rax
	leaq	-816(%rbp), %rax
	pushq	%rax
	leaq	350476+__BLNK__(%rip), %r9
	leaq	343136+__BLNK__(%rip), %r8
	leaq	350488+__BLNK__(%rip), %rax
	movq	%rax, %rcx
	leaq	350484+__BLNK__(%rip), %rax
	movq	%rax, %rdx
	leaq	350480+__BLNK__(%rip), %rax
	movq	%rax, %rsi
	leaq	263136+__BLNK__(%rip), %rax
	movq	%rax, %rdi
	call	leqt1f_@PLT
	addq	$16, %rsp
	call	wlift_
.L480:
	movl	257376+__BLNK__(%rip), %eax
	cmpl	$1, %eax
	jne	.L483
	movl	$2, 257376+__BLNK__(%rip)
	jmp	.L485
.L483:
	movl	$1, 257376+__BLNK__(%rip)
	jmp	.L485
.L487:
	nop
	movl	$0, %eax
	call	vlmres_@PLT
	movl	$0, %edx
	movl	$0, %esi
	movl	$0, %edi
	call	_gfortran_stop_string@PLT
	.cfi_endproc
.LFE24:
	.size	MAIN__, .-MAIN__
	.globl	main
	.type	main, @function
main:
.LFB25:
	.cfi_startproc
	pushq	%rbp
	.cfi_def_cfa_offset 16
	.cfi_offset 6, -16
	movq	%rsp, %rbp
	.cfi_def_cfa_register 6
	subq	$16, %rsp
	movl	%edi, -4(%rbp)
	movq	%rsi, -16(%rbp)
	movq	-16(%rbp), %rdx
	movl	-4(%rbp), %eax
	movq	%rdx, %rsi
	movl	%eax, %edi
	call	_gfortran_set_args@PLT
	leaq	options.26.0(%rip), %rax
	movq	%rax, %rsi
	movl	$7, %edi
	call	_gfortran_set_options@PLT
	call	MAIN__
	movl	$0, %eax
	leave
	.cfi_def_cfa 7, 8
	ret
	.cfi_endproc
.LFE25:
	.size	main, .-main
	.comm	__BLNK__,354576,32
	.comm	vlmfix_,4,16
	.local	coefx2.11
	.comm	coefx2.11,80000,32
	.local	coefy2.10
	.comm	coefy2.10,80000,32
	.local	coefz2.9
	.comm	coefz2.9,80000,32
	.local	xowl.8
	.comm	xowl.8,1600,32
	.local	yowl.7
	.comm	yowl.7,1600,32
	.local	zowl.6
	.comm	zowl.6,1600,32
	.local	xowr.5
	.comm	xowr.5,1600,32
	.local	yowr.4
	.comm	yowr.4,1600,32
	.local	zowr.3
	.comm	zowr.3,1600,32
	.local	nodel.2
	.comm	nodel.2,800,32
	.local	noder.1
	.comm	noder.1,800,32
	.section	.rodata
	.align 16
	.type	options.26.0, @object
	.size	options.26.0, 28
options.26.0:
	.long	2116
	.long	4095
	.long	0
	.long	1
	.long	1
	.long	0
	.long	31
	.align 8
.LC1:
	.long	0
	.long	1072693248
	.align 8
.LC2:
	.long	0
	.long	1080459264
	.align 8
.LC3:
	.long	1073741824
	.long	1065646817
	.align 8
.LC4:
	.long	0
	.long	1071644672
	.align 16
.LC5:
	.long	-1
	.long	2147483647
	.long	0
	.long	0
	.align 8
.LC6:
	.long	-536870912
	.long	1041313291
	.align 8
.LC9:
	.long	0
	.long	1073741824
	.align 16
.LC10:
	.long	0
	.long	-2147483648
	.long	0
	.long	0
	.align 8
.LC13:
	.long	0
	.long	1070596096
	.align 8
.LC14:
	.long	-1610612736
	.long	1048238066
	.align 8
.LC15:
	.long	-536870912
	.long	1044740494
	.align 8
.LC26:
	.long	0
	.long	1079410688
	.align 8
.LC36:
	.long	0
	.long	1076101120
	.align 8
.LC37:
	.long	0
	.long	1077477376
	.align 8
.LC40:
	.long	-536870912
	.long	1062232653
	.align 8
.LC42:
	.long	0
	.long	1074790400
	.align 8
.LC43:
	.long	0
	.long	1072168960
	.align 8
.LC44:
	.long	1413754136
	.long	1074340347
	.align 8
.LC45:
	.long	-1610612736
	.long	1070176665
	.align 8
.LC46:
	.long	0
	.long	1077411840
	.align 8
.LC47:
	.long	-1610612736
	.long	1069128089
	.align 8
.LC48:
	.long	0
	.long	1077149696
	.align 8
.LC49:
	.long	-1073741824
	.long	1072441589
	.align 8
.LC50:
	.long	-1610612736
	.long	1070890955
	.align 8
.LC51:
	.long	0
	.long	1075904512
	.ident	"GCC: (Debian 12.2.0-14+deb12u1) 12.2.0"
	.section	.note.GNU-stack,"",@progbits
